# SPDX-License-Identifier: MIT
rfa_add_test(NAME test_uorb SRCS test_uorb.cpp LIBS uorb_msgs)
rfa_add_test(NAME test_uorb_stress SRCS test_uorb_stress.cpp LIBS uorb_msgs LABELS stress)
rfa_add_test(NAME test_work_queue SRCS test_work_queue.cpp LIBS rfa_work_queue uorb_msgs)
rfa_add_test(NAME test_work_queue_threaded SRCS test_work_queue_threaded.cpp LIBS rfa_posix LABELS stress)
rfa_add_test(NAME test_param_store SRCS test_param_store.cpp LIBS rfa_param_store)
rfa_add_test(NAME test_params SRCS test_params.cpp LIBS rfa_params vehicle_model_params)
rfa_add_test(NAME test_shell SRCS test_tokenizer.cpp test_script_interpreter.cpp test_module_registry.cpp LIBS rfa_module)
rfa_add_test(NAME test_decimal_number SRCS test_decimal_number.cpp LIBS rfa_text)
