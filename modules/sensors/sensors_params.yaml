# SPDX-License-Identifier: MIT
group: Sensors
parameters:
  SENS_ACC_CUTOFF:
    type: float
    default: 60.0
    min: 1.0
    max: 160.0
    unit: Hz
    description: Accelerometer low-pass cutoff (below half the IMU rate).
  SENS_GYR_CUTOFF:
    type: float
    default: 80.0
    min: 1.0
    max: 160.0
    unit: Hz
    description: Gyroscope low-pass cutoff (below half the IMU rate).
  SENS_AACC_CUTOFF:
    type: float
    default: 30.0
    min: 1.0
    max: 160.0
    unit: Hz
    description: Low-pass cutoff of the angular acceleration (derivative of the filtered gyro).
    reboot_required: true
  SENS_IMU_RATE:
    type: float
    default: 333.333
    min: 50.0
    max: 8000.0
    unit: Hz
    description: Nominal IMU sample rate the filters are designed for.
    reboot_required: true
  SENS_ESC_TOUT:
    type: int32
    default: 20
    min: 1
    max: 1000
    unit: ms
    description: An ESC without a good telemetry word for this long is reported offline.
    reboot_required: true
