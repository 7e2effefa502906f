id: syn-2913
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+squat+hands_on_hips+wave_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: squat
  left_arm_pose: hands_on_hips
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.18526219731767482, volume: 0.10356086113661873,
  height: 0.7989672364672366}
- {id: 1, label: LEG_B, length: 0.2243843464135923, volume: 0.2523211917151311, height: 0.2184480676328502}
- {id: 2, label: LOWBODY, length: 0.03899637757901883, volume: 0.0528517498214468,
  height: 0.44521604938271603}
- {id: 3, label: BODY, length: 0.06136557482334939, volume: 0.13345576981940618, height: 0.5357142857142858}
- {id: 4, label: HEAD, length: 0.07776458441757389, volume: 0.11355984083256812, height: 0.7765522875816994}
- {id: 5, label: LOWBODY, length: 0.02051378607011806, volume: 0.018875624936231,
  height: 0.41377314814814814}
- {id: 6, label: ARM_A, length: 0.18230526418647233, volume: 0.13549637792062036,
  height: 0.5944308278867102}
- {id: 7, label: LEG_A, length: 0.20940786919220034, volume: 0.18987858381797776,
  height: 0.19995590828924162}
edges:
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [5, 6]
- [5, 7]
- [6, 7]
