# State estimator (services/estimator/core): 60 Hz mocap poses to vehicle states, one filter per vehicle.
# Every key is required; a missing, unknown, negative or out-of-range key is an error naming it.
# The figures quoted are from services/estimator/core/test (0.5 mm / 0.005 rad mocap noise, 60 Hz).
estimator:
  # Mocap noise, one sigma per axis. 0.5 mm is the upper end of a calibrated OptiTrack or Vicon on a
  # Crazyflie-sized marker set; the attitude is about that over the ~4 cm marker spread, averaged
  # over four markers.
  position_sigma_m: 0.0005
  attitude_sigma_rad: 0.005
  # Flight process noise. The translation is constant-acceleration (a hop is ballistic, a constant -g),
  # driven by white jerk: the acceleration wanders by sqrt(q t), 3 m/s^2 in 0.1 s, a brisk manoeuvre
  # of the Lee controller. Velocity noise is then 0.046 m/s RMS against 0.075 for differencing poses;
  # lower smooths more but lags manoeuvres. The rate wanders 1 rad/s in 0.1 s: rate noise 0.37 rad/s
  # RMS against 0.76 for differencing.
  jerk_density_m2ps5: 100.0
  angular_accel_density_rad2ps3: 10.0
  # The impact hypothesis, tried when a pose fails the gate under flight noise: one velocity (rate)
  # jump between two poses. The spring's ~300 m/s^2 for ~20 ms reverses up to ~6 m/s (two sigma here;
  # the shipped plant dropped from 0.3 m goes from -2.3 to +1.2 m/s), a position error of up to 10 cm
  # one frame later, 3.4 sigma: it passes, while a 0.5 m outlier, at 17 sigma, does not. A tilted
  # touchdown kicks the rates by up to ~10 rad/s. Tried only below 0.15 m: the stick is 18 mm long
  # and a rebound climbs at most a few centimetres per frame; higher up a jump is a glitch, and gated.
  impact_velocity_sigma_mps: 3.0
  impact_rate_sigma_radps: 6.0
  impact_max_height_m: 0.15
  # Uncertainty of the unknown derivatives when a filter starts from one pose: any launch or fall
  # speed, hover or free fall, any tumbling rate.
  initial_velocity_sigma_mps: 2.0
  initial_accel_sigma_mps2: 10.0
  initial_rate_sigma_radps: 10.0
  # Chi-square, 3 degrees of freedom, p = 0.999, on the position and on the attitude innovation:
  # a good pose is gated about once in 500.
  gate_nis: 16.27
  # 50 ms at 60 Hz: a glitch rarely lasts three frames, and a real jump (picked up, hit) is followed
  # after that. Also: this many out-of-order stamps in a row mean the clock stepped back.
  reinit_after_rejections: 3
  # Six frames of prediction after the last fused pose (kPredicting), then kInvalid; in cruise the
  # prediction is off by ~6 mm at 0.1 s.
  predict_for_s: 0.1
  # Three missed frames before tick() reports a vehicle whose poses stopped.
  pose_timeout_s: 0.05
  # Float quaternions from NatNet or VRPN are unit to ~1e-7; 1e-3 only catches decoding bugs.
  quaternion_norm_tolerance: 0.001
  # No vehicle count here: the estimator keeps as many vehicles as its DDS endpoints hold instances (256 in
  # deploy/dds/profiles.xml, the bound every service checks its fleet against), and refuses poses of more.
