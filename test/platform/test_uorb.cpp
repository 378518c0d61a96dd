// SPDX-License-Identifier: MIT
// Publish / copy / update semantics, queue overflow accounting, multi-instance limits, callbacks.
#include <gtest/gtest.h>

#include <uORB/Publication.hpp>
#include <uORB/Subscription.hpp>
#include <uORB/SubscriptionCallback.hpp>
#include <uORB/SubscriptionInterval.hpp>
#include <uORB/topics/all_topics.hpp>
#include <uORB/topics/orb_test.hpp>
#include <uORB/topics/orb_test_large.hpp>
#include <uORB/topics/orb_test_queue.hpp>
#include <uORB/topics/vehicle_odometry.hpp>

namespace
{

orb_test_s make(uint64_t sequence)
{
	orb_test_s m{};
	m.timestamp = 1000 + sequence;
	m.sequence = sequence;
	m.checksum = sequence * 3;
	return m;
}

orb_test_queue_s make_queued(uint64_t sequence)
{
	orb_test_queue_s m{};
	m.sequence = sequence;
	return m;
}

TEST(Uorb, NothingBeforeTheFirstPublish)
{
	uORB::Bus bus;
	uORB::Subscription<orb_test_s> sub{topic::orb_test, 0, bus};
	orb_test_s out{};
	EXPECT_FALSE(sub.advertised());
	EXPECT_FALSE(sub.updated());
	EXPECT_FALSE(sub.update(out));
	EXPECT_FALSE(sub.copy(out));
}

TEST(Uorb, UpdateConsumesCopyReturnsLatest)
{
	uORB::Bus bus;
	uORB::Publication<orb_test_s> pub{topic::orb_test, bus};
	uORB::Subscription<orb_test_s> sub{topic::orb_test, 0, bus};
	ASSERT_TRUE(pub.advertise());
	EXPECT_FALSE(sub.updated()) << "advertised but not published";

	ASSERT_TRUE(pub.publish(make(7)));
	EXPECT_TRUE(sub.updated());
	orb_test_s out{};
	ASSERT_TRUE(sub.update(out));
	EXPECT_EQ(out.sequence, 7u);
	EXPECT_EQ(out.checksum, 21u);
	EXPECT_FALSE(sub.updated());
	EXPECT_FALSE(sub.update(out));

	orb_test_s again{};
	EXPECT_TRUE(sub.copy(again)) << "copy works without a new message";
	EXPECT_EQ(again.sequence, 7u);
	EXPECT_EQ(sub.lost_count(), 0u);
}

TEST(Uorb, LateSubscriberSeesTheCurrentState)
{
	uORB::Bus bus;
	uORB::Publication<orb_test_s> pub{topic::orb_test, bus};
	pub.publish(make(1));
	pub.publish(make(2));
	uORB::Subscription<orb_test_s> sub{topic::orb_test, 0, bus};
	orb_test_s out{};
	ASSERT_TRUE(sub.update(out));
	EXPECT_EQ(out.sequence, 2u);
	EXPECT_FALSE(sub.update(out));
	EXPECT_EQ(sub.lost_count(), 0u) << "messages before subscribing are not lost";
}

TEST(Uorb, QueueDeliversInOrderAndCountsExactlyTheLost)
{
	uORB::Bus bus;
	uORB::Publication<orb_test_queue_s> pub{topic::orb_test_queue, bus};
	pub.advertise();
	uORB::Subscription<orb_test_queue_s> sub{topic::orb_test_queue, 0, bus};
	ASSERT_TRUE(sub.subscribe());
	ASSERT_EQ(orb_test_queue_s::ORB_QUEUE_LENGTH, 16);

	for (uint64_t i = 0; i < 10; i++) {
		pub.publish(make_queued(i));
	}

	orb_test_queue_s out{};

	for (uint64_t i = 0; i < 10; i++) {
		ASSERT_TRUE(sub.update(out));
		EXPECT_EQ(out.sequence, i);
	}

	EXPECT_EQ(sub.lost_count(), 0u) << "within the queue nothing is lost";

	for (uint64_t i = 10; i < 50; i++) {
		pub.publish(make_queued(i));
	}

	std::vector<uint64_t> received;

	while (sub.update(out)) {
		received.push_back(out.sequence);
	}

	ASSERT_EQ(received.size(), 16u);
	EXPECT_EQ(received.front(), 34u);
	EXPECT_EQ(received.back(), 49u);
	EXPECT_EQ(sub.lost_count(), 24u) << "40 published, 16 kept";
	EXPECT_EQ(bus.find(topic::orb_test_queue.meta, 0)->lost_total(), 24u);
}

TEST(Uorb, SingleSlotTopicLosesAllButTheLatest)
{
	uORB::Bus bus;
	uORB::Publication<orb_test_s> pub{topic::orb_test, bus};
	pub.advertise();
	uORB::Subscription<orb_test_s> sub{topic::orb_test, 0, bus};
	sub.subscribe();

	for (uint64_t i = 0; i < 5; i++) {
		pub.publish(make(i));
	}

	orb_test_s out{};
	ASSERT_TRUE(sub.update(out));
	EXPECT_EQ(out.sequence, 4u);
	EXPECT_EQ(sub.lost_count(), 4u);

	// copy() skips the queue on purpose and counts nothing.
	pub.publish(make(5));
	pub.publish(make(6));
	ASSERT_TRUE(sub.copy(out));
	EXPECT_EQ(out.sequence, 6u);
	EXPECT_EQ(sub.lost_count(), 4u);
	EXPECT_FALSE(sub.updated());
}

TEST(Uorb, MultiInstanceLimit)
{
	uORB::Bus bus;
	std::vector<std::unique_ptr<uORB::PublicationMulti<orb_test_s>>> pubs;

	for (int i = 0; i < uORB::kMaxInstances; i++) {
		pubs.push_back(std::make_unique<uORB::PublicationMulti<orb_test_s>>(topic::orb_test, bus));
		ASSERT_TRUE(pubs.back()->advertise());
		EXPECT_EQ(pubs.back()->instance(), i);
		pubs.back()->publish(make(100 + i));
	}

	uORB::PublicationMulti<orb_test_s> extra{topic::orb_test, bus};
	EXPECT_FALSE(extra.advertise()) << "past the limit";
	EXPECT_EQ(extra.instance(), -1);
	EXPECT_FALSE(extra.publish(make(0)));

	for (int i = 0; i < uORB::kMaxInstances; i++) {
		uORB::Subscription<orb_test_s> sub{topic::orb_test, static_cast<uint8_t>(i), bus};
		orb_test_s out{};
		ASSERT_TRUE(sub.copy(out));
		EXPECT_EQ(out.sequence, 100u + i);
	}

	uORB::Subscription<orb_test_s> past{topic::orb_test, uORB::kMaxInstances, bus};
	EXPECT_FALSE(past.subscribe());

	// A released instance can be claimed again.
	pubs[2].reset();
	ASSERT_TRUE(extra.advertise());
	EXPECT_EQ(extra.instance(), 2);
}

TEST(Uorb, TopicsSharingAMessageTypeAreSeparate)
{
	uORB::Bus bus;
	uORB::Publication<vehicle_odometry_s> estimate{topic::vehicle_odometry, bus};
	uORB::Publication<vehicle_odometry_s> truth{topic::vehicle_odometry_groundtruth, bus};
	vehicle_odometry_s m{};
	m.position_m[0] = 1.f;
	estimate.publish(m);
	m.position_m[0] = 2.f;
	truth.publish(m);
	uORB::Subscription<vehicle_odometry_s> sub{topic::vehicle_odometry, 0, bus};
	vehicle_odometry_s out{};
	ASSERT_TRUE(sub.copy(out));
	EXPECT_EQ(out.position_m[0], 1.f);
}

class CountingCallback final : public uORB::SubscriptionCallback
{
public:
	using SubscriptionCallback::SubscriptionCallback;
	void call() override { calls++; }
	int calls{0};
};

TEST(Uorb, CallbackOncePerPublishUntilUnregistered)
{
	uORB::Bus bus;
	CountingCallback callback{topic::orb_test.meta, 0, bus};
	ASSERT_TRUE(callback.register_callback()) << "works before anyone advertised";
	uORB::Publication<orb_test_s> pub{topic::orb_test, bus};
	pub.publish(make(1));
	pub.publish(make(2));
	EXPECT_EQ(callback.calls, 2);
	callback.unregister_callback();
	pub.publish(make(3));
	EXPECT_EQ(callback.calls, 2);
}

TEST(Uorb, IntervalSubscriptionRateLimitsInLockstep)
{
	hrt::enable_lockstep(0);
	uORB::Bus bus;
	uORB::Publication<orb_test_s> pub{topic::orb_test, bus};
	uORB::SubscriptionInterval<orb_test_s> sub{topic::orb_test, 100000, 0, bus};
	int delivered = 0;
	orb_test_s out{};

	for (hrt_abstime t = 0; t < 1000000; t += 5000) {  // 200 Hz for one second
		hrt::lockstep_advance_to(t);
		pub.publish(make(t));
		delivered += sub.update(out) ? 1 : 0;
	}

	EXPECT_EQ(delivered, 10) << "10 Hz out of 200 Hz";
	hrt::disable_lockstep();
}

TEST(Uorb, GeneratedMetadataMatchesTheStructs)
{
	EXPECT_EQ(sizeof(orb_test_s), 64u);
	EXPECT_EQ(sizeof(orb_test_large_s), 1024u);
	EXPECT_STREQ(topic::orb_test.meta->o_fields,
		     "uint64_t timestamp;uint64_t sequence;uint64_t checksum;uint64_t[5] payload;");

	const orb_metadata *odometry = uORB::find_topic("vehicle_odometry_groundtruth");
	ASSERT_NE(odometry, nullptr);
	EXPECT_STREQ(odometry->o_type, "vehicle_odometry");
	EXPECT_EQ(odometry->o_size, sizeof(vehicle_odometry_s));
	EXPECT_EQ(std::string(odometry->o_fields).find("uint64_t timestamp;"), 0u) << "timestamp first";
	EXPECT_NE(std::string(odometry->o_fields).find("_padding0;"), std::string::npos);
	EXPECT_EQ(uORB::find_topic("no_such_topic"), nullptr);

	for (size_t i = 0; i < uORB::all_topics().size(); i++) {
		EXPECT_EQ(uORB::all_topics()[i]->o_id, i);
		EXPECT_EQ(uORB::all_topics()[i]->o_size % 8, 0u);
	}
}

TEST(Uorb, PrinterShowsEveryField)
{
	orb_test_s m = make(42);
	std::string text;
	topic::orb_test.meta->o_print(&m, text);
	EXPECT_NE(text.find("sequence: 42"), std::string::npos) << text;
	EXPECT_NE(text.find("payload: [0, 0, 0, 0, 0]"), std::string::npos) << text;
}

}  // namespace
