# SPDX-License-Identifier: MIT
group: Logging
parameters:
  SDLOG_MODE:
    type: int32
    default: 1
    min: 0
    max: 1
    unit: ''
    description: "When to log: 0 while armed (a file per flight), 1 from boot until shutdown."
    reboot_required: true
  SDLOG_UTC_OFFSET:
    type: int32
    default: 0
    min: -1000
    max: 1000
    unit: min
    description: "The local time's offset from UTC, written to each log as time_ref_utc (in seconds, as PX4 does) so that a log viewer shows local times."
