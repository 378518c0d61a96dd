// SPDX-License-Identifier: MIT
#pragma once

#include "Bus.hpp"
#include "DeviceNode.hpp"
#include "Topic.hpp"

namespace uORB
{

/// Publisher of instance 0 of a topic. Several Publications of one topic share that instance.
/// advertise() allocates the node (call it at init); publish() then only copies into the ring.
/// A publish() before advertise() advertises first, once.
template<typename T>
class Publication
{
public:
	explicit Publication(Topic<T> topic, Bus &bus = Bus::global()) : _bus(&bus), _meta(topic.meta) {}
	~Publication() { unadvertise(); }

	Publication(const Publication &) = delete;
	Publication &operator=(const Publication &) = delete;

	bool advertise()
	{
		if (_node == nullptr) {
			_node = _bus->get_or_create(_meta, 0);

			if (_node != nullptr) {
				_node->add_publisher();
			}
		}

		return _node != nullptr;
	}

	void unadvertise()
	{
		if (_node != nullptr) {
			_node->remove_publisher();
			_node = nullptr;
		}
	}

	bool advertised() const { return _node != nullptr; }

	bool publish(const T &message)
	{
		if (_node == nullptr && !advertise()) {
			return false;
		}

		_node->publish(&message);
		return true;
	}

	const orb_metadata *meta() const { return _meta; }

private:
	Bus *_bus;
	const orb_metadata *_meta;
	DeviceNode *_node{nullptr};
};

/// Publisher that owns one instance of a topic exclusively: the first free one of kMaxInstances.
/// advertise() fails (false, logged) when every instance has a publisher.
template<typename T>
class PublicationMulti
{
public:
	explicit PublicationMulti(Topic<T> topic, Bus &bus = Bus::global()) : _bus(&bus), _meta(topic.meta) {}
	~PublicationMulti() { unadvertise(); }

	PublicationMulti(const PublicationMulti &) = delete;
	PublicationMulti &operator=(const PublicationMulti &) = delete;

	bool advertise()
	{
		if (_node == nullptr) {
			_node = _bus->advertise_multi(_meta);
		}

		return _node != nullptr;
	}

	void unadvertise()
	{
		if (_node != nullptr) {
			_node->remove_publisher();
			_node = nullptr;
		}
	}

	bool advertised() const { return _node != nullptr; }

	/// The claimed instance, -1 before a successful advertise().
	int instance() const { return _node != nullptr ? _node->instance() : -1; }

	bool publish(const T &message)
	{
		if (_node == nullptr && !advertise()) {
			return false;
		}

		_node->publish(&message);
		return true;
	}

private:
	Bus *_bus;
	const orb_metadata *_meta;
	DeviceNode *_node{nullptr};
};

}  // namespace uORB
