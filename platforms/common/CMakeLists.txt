# SPDX-License-Identifier: MIT
# Platform libraries shared by every board. Include paths are this folder: <uORB/...>, <time/...>.
set(common_include ${CMAKE_CURRENT_SOURCE_DIR})

add_library(rfa_time STATIC time/hrt.cpp time/TimePump.cpp)
target_include_directories(rfa_time PUBLIC ${common_include})

find_package(Threads REQUIRED)
add_library(rfa_uorb STATIC
	uORB/Bus.cpp
	uORB/DeviceNode.cpp
	uORB/Subscription.cpp
	uORB/SubscriptionCallback.cpp
)
target_include_directories(rfa_uorb PUBLIC ${common_include})
target_link_libraries(rfa_uorb PUBLIC rfa_time Threads::Threads)

add_library(rfa_work_queue STATIC
	work_queue/ScheduledWorkItem.cpp
	work_queue/Scheduler.cpp
	work_queue/ThreadPriority.cpp
	work_queue/WorkItem.cpp
	work_queue/WorkQueue.cpp
)
target_include_directories(rfa_work_queue PUBLIC ${common_include})
target_link_libraries(rfa_work_queue PUBLIC rfa_time Threads::Threads)

# Whole small regular files for the shell and the parameter store (scripts, parameter files).
# Strict decimal numbers for everything an operator or a file gives (no hex, inf, nan, blanks).
add_library(rfa_text STATIC text/DecimalNumber.cpp)
target_include_directories(rfa_text PUBLIC ${common_include})

add_library(rfa_file STATIC file/RegularFile.cpp)
target_include_directories(rfa_file PUBLIC ${common_include})

# The store is table-agnostic (unit-tested with its own tables); rfa_params binds the build's table.
add_library(rfa_param_store STATIC param/ParamStore.cpp)
target_include_directories(rfa_param_store PUBLIC ${common_include})
target_link_libraries(rfa_param_store PUBLIC rfa_file rfa_text)

add_library(rfa_shell STATIC
	shell/CommandRegistry.cpp
	shell/Console.cpp
	shell/Environment.cpp
	shell/ScriptInterpreter.cpp
	shell/Tokenizer.cpp
)
target_include_directories(rfa_shell PUBLIC ${common_include})
target_link_libraries(rfa_shell PUBLIC rfa_file rfa_text Threads::Threads)

add_library(rfa_module STATIC
	module/ModuleBase.cpp
	module/ModuleRegistry.cpp
)
target_include_directories(rfa_module PUBLIC ${common_include})
target_link_libraries(rfa_module PUBLIC rfa_shell rfa_work_queue rfa_uorb uorb_msgs)

# The daemon's shell with the system commands; needs the build's topics and parameters.
add_library(rfa_system_shell STATIC
	shell/Shell.cpp
	shell/commands/listener_command.cpp
	shell/commands/param_command.cpp
	shell/commands/sleep_command.cpp
	shell/commands/system_commands.cpp
	shell/commands/uorb_command.cpp
	shell/VehicleCommandClient.cpp
)
target_link_libraries(rfa_system_shell PUBLIC rfa_module rfa_params uorb_msgs rfa_build_info)
