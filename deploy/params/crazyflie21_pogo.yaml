# Crazyflie 2.1 with the PogoDrone pogo stick (paper section II, facts.md section 3).
vehicle:
  mass_kg: 0.033                # 29 g Crazyflie with battery + 4 g pogo stick
  inertia_kgm2: [16.571710e-6, 16.655602e-6, 29.261652e-6]  # firmware's system identification
  gravity_mps2: 9.81
  arm_length_m: 0.046
  thrust_to_torque_m: 0.006993
  rotor_force_max_n: 0.12       # per rotor, stock 2.1 propellers
  motor_time_constant_s: 0.0     # off; the Crazyflie's measured command-to-thrust lag is 0.065 s (Foerster 2015, "System
                                # Identification of the Crazyflie 2.0 Nano Quadrocopter", ETH, eq. 3.16; an upper bound)
  thrust_scale: 1.0             # real force over the thrust curve's at the same PWM; 1: as the curve (facts.md section 3)
  rotor_drag_kgprad: [0.0, 0.0, 0.0]  # off; measured: [9.1785e-7, 9.1785e-7, 10.311e-7] (Foerster 2015, eq. 4.8: F = -K sum(omega) v_body,
                                # identified in 2-4 m/s wind; below 2 m/s an extrapolation)
  thrust_coefficient_npradps2: 1.9e-8  # f / omega^2 at hover, from Foerster 2015 eqs. 3.3-3.4 (0.0687 N at 1901 rad/s)
pogo:
  spring_k_npm: 394.58          # measured (paper)
  damping_nspm: 0.8             # same damping ratio as the planar study's b = 1.0 (not measured)
  rest_length_m: 0.01788        # spring length (paper)
  min_length_m: 0.004           # plunger travel end (assumed: not given in the paper)
  stop_restitution: 0.2
noise:
  rotor_sigma: 0.02
  rotor_interval_s: 0.001       # each rotor's factor drawn once per 1 ms and held: the same noise at any dt
  ground_sigma_rad: 0.1
power:                          # energy_j: momentum-theory rotor power (common/model/include/pogo/model/rotor_power.hpp)
  air_density_kgpm3: 1.225      # ISA sea level (U.S. Standard Atmosphere 1976); an indoor lab at 20 C is about 2 % lower
  propeller_diameter_m: 0.045   # Crazyflie 2.X stock propellers, "Size: 45 mm" (Bitcraze propeller pack datasheet)
  figure_of_merit: 0.17         # ideal induced power over battery power near hover, motor and driver included: from Bitcraze's
                                # 2015 "PWM to Thrust" table (current and voltage against thrust; 0.16 at 24.4 g, 0.18 at 28.6 g)
  idle_power_w: 0.96            # same table, motors off: 0.24 A at 4.01 V (a Crazyflie 2.0 with test boards: an upper bound)
controller:                     # the firmware's Lee controller defaults
  kp_pos_1ps2: [7.0, 7.0, 7.0]
  kd_pos_1ps: [4.0, 4.0, 4.0]
  k_rot_nmprad: [0.007, 0.007, 0.008]
  k_rate_nmsprad: [0.00115, 0.00115, 0.002]
bhc:
  sphere_radius_m: 0.1          # the lab code's 0.1 m sphere
  max_rate_radps: 0.5
  max_speed_mps: 0.1
  descend_thrust_n: 0.0326      # four motors at PWM 10000 through the measured thrust curve
scenario:
  start_m: [0.0, 0.0, 0.1]
  goal_m: [0.0, 0.0, 0.3]       # the best real-robot height
  yaw_rad: 0.0
  t_final_s: 18.0
  dt_s: 0.001
  integrator: rk4
