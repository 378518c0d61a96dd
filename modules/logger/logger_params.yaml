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
