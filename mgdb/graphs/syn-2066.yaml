id: syn-2066
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+squat+hands_on_hips+wave_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: squat
  left_arm_pose: hands_on_hips
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.2004490921299907, volume: 0.10405770964833183, height: 0.7916666666666667}
- {id: 1, label: LEG_B, length: 0.22793739499920726, volume: 0.25951307484220015,
  height: 0.2263271162123386}
- {id: 2, label: BODY, length: 0.06779725966183146, volume: 0.15978358881875562, height: 0.5303921568627451}
- {id: 3, label: HEAD, length: 0.08346051509109015, volume: 0.11253381424706942, height: 0.7785467128027684}
- {id: 4, label: LOWARM_A, length: 0.022455590133944405, volume: 0.027051397655545532,
  height: 0.4088235294117647}
- {id: 5, label: ARM_A, length: 0.19618039488069158, volume: 0.1495942290351668, height: 0.5873440285204992}
- {id: 6, label: LEG_A, length: 0.20171975310324447, volume: 0.1874661857529306, height: 0.20123839009287933}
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
