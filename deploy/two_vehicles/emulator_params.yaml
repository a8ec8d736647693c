# The plant emulator with two PogoDrones 0.6 m apart (deploy/emulator_two_vehicles.yaml); otherwise as
# deploy/emulator_params.yaml. Every key is required.
seed: 1                                          # every random stream of the emulator derives from it
plant_params_file: ../params/crazyflie21_pogo.yaml  # vehicle, pogo stick, noise, integrator; relative to this file
crtp_base_port: 19950       # the i-th vehicle below takes CRTP datagrams (udp://) on crtp_base_port + i
stand:                      # a stand under each vehicle's start pose, as the lab's (vehicle_sim.hpp): a cup on a post,
  enabled: true             # its rim where the foot is at start_m; the vehicle starts held in it and lands back in it
  capture_radius_m: 0.015   # a foot coming down this close to the cup's centre is caught (its funnel's reach)
  max_arrival_speed_mps: 0.3  # a foot arriving faster bounces out of the cup
  restitution: 0.3          # of its downward speed, for a foot that bounces out
vehicles:                   # one entry per vehicle, as in the mocap bridge's file
  - vehicle_id: 1           # graph vehicle id and NatNet rigid-body streaming id
    rigid_body_name: cf1
    start_m: [0.0, -0.3, 0.1]  # on its stand, beside the spot the tools fly above
    start_yaw_rad: 0.0
  - vehicle_id: 2
    rigid_body_name: cf2
    start_m: [0.6, -0.3, 0.1]
    start_yaw_rad: 0.0
mocap:
  rate_hz: 60.0
  latency_s: 0.005        # exposure to transmit
  position_noise_m: 0.0002
  drop_probability: 0.0
  up_axis: y              # Motive's default, which deploy/mocap_bridge.yaml converts to Z-up
  clock_hz: 1000000       # NatNet high_res_clock_frequency of the timing suffix
attitude_controller:      # the firmware's Lee controller defaults (facts.md section 3)
  k_rot_nmprad: [0.007, 0.007, 0.008]
  k_rate_nmsprad: [0.00115, 0.00115, 0.002]
  gyro_noise_radps: 0.0
battery:                  # the 1S LiPo (services/emulator/core/include/pogo/emulator/battery.hpp)
  capacity_mah: 250.0     # the Crazyflie 2.1's stock cell (Bitcraze datasheet)
  internal_resistance_ohm: 0.15  # derived from Bitcraze's "PWM to Thrust" table: 4.01 V at 0.24 A, 3.67 V at 2.11 A
  initial_charge: 1.0     # full at start; a power cycle (pogo emulator reset) keeps the charge
  low_voltage_v: 3.2      # the firmware's PM_BAT_LOW_VOLTAGE (platform_defaults_cf2.h); param pm.lowVoltage
  critical_voltage_v: 3.0 # PM_BAT_CRITICAL_LOW_VOLTAGE: shut-down after the timeout in lowPower; param pm.criticalLowVoltage
  low_timeout_s: 5.0      # PM_BAT_LOW_TIMEOUT and PM_BAT_CRITICAL_LOW_TIMEOUT
firmware:                 # what the emulated Crazyflies' firmware serves (services/emulator/core crazyflie.hpp)
  description_file: ../firmware/crazyflie21.yaml  # its log and param TOCs: crazyflie21 (a stock 2.1), crazyflie_sitl (no
                                               # power manager, as the CrazySim build), minimal (fast fleet connects)
  protocol_version: 7     # 7: the 2023-2025 firmware, arming on the platform port; 12: the supervisor port as well
  auto_arm: true          # a stock Crazyflie 2.1 arms itself; false: a CONFIG_MOTORS_REQUIRE_ARMING build
  client_base_port: 0     # not 0: vehicle i also answers CRTP on this port + i; cflib's UDP scan looks at 19850..19859
                          # (deploy/emulator.yaml sets $(port 19850): the demo graph's vehicle is found by cfclient)
  receive_loss: 0.0       # fault injection: this share of received datagrams is lost (a full receive queue)
