# SPDX-License-Identifier: MIT
# Thin wrapper around CMake + Ninja, PX4 style:
#   make rfa_sitl_default     build the SITL board (build/rfa_sitl_default)
#   make run                  set up, build, fly the headline SITL scenario headless
#   make test                 set up, build, run every test (plus sanitizer trees and fuzzers)
#   make bench                benchmarks
#   make campaign             the long validation campaign (FAR, MDR, SucR with confidence bounds)
#   make <vendor>_<model>_<label>   any board in boards/
#   make clean | distclean

SHELL := /bin/bash
SRC := $(dir $(abspath $(lastword $(MAKEFILE_LIST))))
BOARDS := $(patsubst boards/%.cmake,%,$(wildcard boards/*/*/*.cmake))
BOARD_TARGETS := $(subst /,_,$(BOARDS))
SITL := build/rfa_sitl_default
JOBS ?= $(shell nproc)
FUZZ_SECONDS ?= 5

.PHONY: all deps run test test_asan test_tsan test_fuzz bench campaign clean distclean $(BOARD_TARGETS)
all: rfa_sitl_default

deps:
	@Tools/setup/install_deps.sh

# $(1): build dir, $(2): board, $(3): extra cmake args
define configure_and_build
	@if [ ! -f $(1)/build.ninja ]; then \
		cmake -S . -B $(1) -G Ninja -DRFA_BOARD=$(2) $(3) > $(1).configure.log 2>&1 || \
			{ cat $(1).configure.log; rm -f $(1)/CMakeCache.txt; exit 1; }; \
	fi
	@ninja -C $(1) $(4)
endef

$(BOARD_TARGETS):
	@Tools/setup/install_deps.sh $@
	@mkdir -p build
	$(call configure_and_build,build/$@,$(subst _,/,$@),,)

run: rfa_sitl_default
	@Tools/sitl/run.sh $(SITL)

test: deps
	@mkdir -p build
	$(call configure_and_build,$(SITL),rfa/sitl/default,,)
	@cd $(SITL) && ctest --output-on-failure -j $(JOBS) --timeout 600
	@$(MAKE) --no-print-directory test_asan test_tsan test_fuzz

# Every test again under AddressSanitizer + UndefinedBehaviorSanitizer, but the long SITL flights
# (label long: the same code paths as the flights kept, several times slower under ASan), the
# load measurement (label load: timing, which a sanitizer distorts) and the daemon end to end
# (label shell: ThreadSanitizer runs it below; its parsers are fuzzed under ASan).
test_asan: deps
	@mkdir -p build
	$(call configure_and_build,build/rfa_sitl_asan,rfa/sitl/default,-DRFA_SANITIZER=address -DRFA_BENCHMARKS=OFF,)
	@cd build/rfa_sitl_asan && ctest --output-on-failure -j $(JOBS) --timeout 600 -LE "long|load|shell"

# Bus and scheduler stress tests and the daemon end to end (simulator thread running) under ThreadSanitizer.
test_tsan: deps
	@mkdir -p build
	$(call configure_and_build,build/rfa_sitl_tsan,rfa/sitl/default,-DRFA_SANITIZER=thread -DRFA_BENCHMARKS=OFF,test_uorb_stress test_work_queue_threaded rfa romfs)
	@cd build/rfa_sitl_tsan && TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1" \
		ctest --output-on-failure -j $(JOBS) -L "stress|shell" --timeout 600

# The parsers of outside input under libFuzzer (clang, ASan + UBSan), FUZZ_SECONDS each from a
# copy of their seed corpus in test/fuzz/.
test_fuzz: deps
	@mkdir -p build
	$(call configure_and_build,build/rfa_sitl_fuzz,rfa/sitl/default,-DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DRFA_FUZZ=ON,fuzzers)
	@test/fuzz/run.sh build/rfa_sitl_fuzz $(FUZZ_SECONDS)

bench: rfa_sitl_default
	@Tools/bench/run_benchmarks.sh $(SITL)

campaign: rfa_sitl_default
	@/usr/bin/python3 Tools/bench/validation_campaign.py $(SITL)
	@/usr/bin/python3 Tools/plot/campaign_report.py $(SITL)/bench/campaign/campaign_runs.csv -o $(SITL)/bench/campaign/report

clean:
	@for d in build/*/; do [ -f $$d/build.ninja ] && ninja -C $$d clean >/dev/null; done; true

distclean:
	rm -rf build
