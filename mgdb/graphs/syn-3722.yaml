id: syn-3722
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+t_pose+hands_on_hips+t_pose
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: t_pose
  left_arm_pose: hands_on_hips
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.18497190264564692, volume: 0.11541886837261771,
  height: 0.8481293595434368}
- {id: 1, label: LEG_B, length: 0.23435833865496938, volume: 0.24455263314136433,
  height: 0.26756080927483517}
- {id: 2, label: BODY, length: 0.06721471550785045, volume: 0.14807338360149616, height: 0.6633593196314671}
- {id: 3, label: HEAD, length: 0.08501461177855332, volume: 0.12337469571928991, height: 0.8909321496512366}
- {id: 4, label: LOWBODY, length: 0.012937896838588382, volume: 0.012408715786973817,
  height: 0.5568942436412315}
- {id: 5, label: ARM_A, length: 0.1950363155552013, volume: 0.16867541411862494, height: 0.7354975457385096}
- {id: 6, label: LEG_A, length: 0.22046621901919028, volume: 0.18749628925963308,
  height: 0.250281124497992}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
