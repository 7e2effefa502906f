id: syn-2062
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+walk_l+hands_on_hips+a_pose
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: walk_l
  left_arm_pose: hands_on_hips
  right_arm_pose: a_pose
nodes:
- {id: 0, label: ARM_B, length: 0.1686501341746623, volume: 0.10817966903073285, height: 0.7351724137931036}
- {id: 1, label: LEG_B, length: 0.2107864530502732, volume: 0.23536643026004725, height: 0.2934472934472933}
- {id: 2, label: BODY, length: 0.0755160238532643, volume: 0.17465721040189125, height: 0.6602777777777776}
- {id: 3, label: HEAD, length: 0.07896215181192962, volume: 0.11905437352245861, height: 0.892549019607843}
- {id: 4, label: LOWBODY, length: 0.013541253635689943, volume: 0.01210401891252955,
  height: 0.5437037037037037}
- {id: 5, label: ARM_A, length: 0.20636797431093934, volume: 0.16340425531914893,
  height: 0.7215238095238096}
- {id: 6, label: LEG_A, length: 0.2461760091632414, volume: 0.18723404255319148, height: 0.24414814814814803}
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
