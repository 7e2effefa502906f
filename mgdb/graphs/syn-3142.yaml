id: syn-3142
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+walk_l+arms_raised+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: walk_l
  left_arm_pose: arms_raised
  right_arm_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.16692610264782368, volume: 0.10175518232712967,
  height: 0.6908270676691728}
- {id: 1, label: LEG_B, length: 0.236215078912759, volume: 0.23241034952337722, height: 0.23187756625606568}
- {id: 2, label: BODY, length: 0.0848115267178242, volume: 0.20245120290512936, height: 0.573879142300195}
- {id: 3, label: HEAD, length: 0.07617461208560707, volume: 0.11454077772734149, height: 0.7678018575851393}
- {id: 4, label: LEG_A, length: 0.2457741187409673, volume: 0.24360720229989408, height: 0.227859649122807}
- {id: 5, label: ARM_A, length: 0.1900985608950188, volume: 0.10523528521712816, height: 0.8371345029239766}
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
