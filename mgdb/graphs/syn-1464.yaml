id: syn-1464
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_r+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_r
  leg_pose: kick_r
nodes:
- {id: 0, label: LEG_B, length: 0.27592064589798804, volume: 0.23493737640079107,
  height: 0.3943376068376068}
- {id: 1, label: HEAD_UPARM, length: 0.10541636184550077, volume: 0.161766644693474,
  height: 0.8971845148315737}
- {id: 2, label: BODY_ARM, length: 0.10686099276742399, volume: 0.24653922214897828,
  height: 0.6794871794871795}
- {id: 3, label: LEG_A, length: 0.3035166032642987, volume: 0.2568226763348715, height: 0.25393162393162394}
- {id: 4, label: ARM_A, length: 0.20828539622478845, volume: 0.0999340804218853, height: 0.8294369029663147}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
