id: syn-2743
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+walk_r+t_pose+arms_raised
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: walk_r
  left_arm_pose: t_pose
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.17232018285700423, volume: 0.0907427341227126, height: 0.8305033353547604}
- {id: 1, label: LEG_B, length: 0.25172548416855406, volume: 0.26027987082884824,
  height: 0.23519693365054184}
- {id: 2, label: HEAD, length: 0.07413894783931921, volume: 0.11582346609257266, height: 0.7570876288659794}
- {id: 3, label: BODY, length: 0.07453580771216888, volume: 0.17954790096878365, height: 0.5826890034364262}
- {id: 4, label: ARM_A, length: 0.18197455252768358, volume: 0.10355220667384285,
  height: 0.7128865979381444}
- {id: 5, label: LEG_A, length: 0.24530502489527, volume: 0.25005382131324005, height: 0.24749281155761274}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
