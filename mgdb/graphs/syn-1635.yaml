id: syn-1635
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+knee_raised_l+upper_arm_on_body_l+arms_forward
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: knee_raised_l
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.20764208211701735, volume: 0.09347373894955799,
  height: 0.8291753291753293}
- {id: 1, label: BODY, length: 0.0752838167818599, volume: 0.13793551742069682, height: 0.6676528599605521}
- {id: 2, label: LEG_B, length: 0.2784436864207861, volume: 0.28861154446177845, height: 0.26651873767258377}
- {id: 3, label: HEAD_UPARM, length: 0.10587285893870617, volume: 0.15418616744669789,
  height: 0.8839406207827261}
- {id: 4, label: LEG_A, length: 0.21972759803837144, volume: 0.2386895475819033, height: 0.47008547008547}
- {id: 5, label: ARM_A, length: 0.11302995770325897, volume: 0.08710348413936558,
  height: 0.7071524966261808}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
