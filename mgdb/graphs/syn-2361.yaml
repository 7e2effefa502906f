id: syn-2361
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+kick_r+arms_forward+hands_on_head
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: kick_r
  left_arm_pose: arms_forward
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: ARM_B, length: 0.18520307078972487, volume: 0.14627861149007124,
  height: 0.9221891288160834}
- {id: 1, label: HEAD, length: 0.03485579056367418, volume: 0.018341670456268, height: 0.9414556962025317}
- {id: 2, label: BODY, length: 0.011647670121120576, volume: 0.01477944520236471,
  height: 0.7594936708860759}
- {id: 3, label: HEAD, length: 0.07974070925143031, volume: 0.06897074427770199, height: 0.8670886075949366}
- {id: 4, label: LEG_B, length: 0.2356597406837013, volume: 0.2453387903592542, height: 0.39853325296363273}
- {id: 5, label: LOWBODY, length: 0.06787653835028468, volume: 0.16348340154615734,
  height: 0.6576652601969057}
- {id: 6, label: ARM_A, length: 0.15968686115913558, volume: 0.10519933303016521,
  height: 0.8261603375527425}
- {id: 7, label: LEG_A, length: 0.22532961908092858, volume: 0.2376080036380173, height: 0.2667205314660202}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 3]
- [2, 3]
- [2, 5]
- [2, 6]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
