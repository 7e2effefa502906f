id: syn-3691
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+walk_l+upper_arm_on_body_l+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: walk_l
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: kick_r
nodes:
- {id: 0, label: UNLABELED, length: 0.02242301763583918, volume: 0.0013819623865889562,
  height: 0.7111111111111111}
- {id: 1, label: UNLABELED, length: 0.016720102160598348, volume: 0.0008411944961845819,
  height: 0.7191358024691358}
- {id: 2, label: ARM_B, length: 0.19983148570801795, volume: 0.11386168359069879,
  height: 0.7915854450942172}
- {id: 3, label: LEG_B, length: 0.22912838353296047, volume: 0.2452682809589617, height: 0.27858293075684387}
- {id: 4, label: BODY, length: 0.07983872430862525, volume: 0.15171543591900497, height: 0.6546840958605666}
- {id: 5, label: HEAD_UPARM, length: 0.10273805699118406, volume: 0.16841915520038453,
  height: 0.8824074074074073}
- {id: 6, label: LEG_A, length: 0.2494070027680105, volume: 0.23511386168359066, height: 0.2505446623093681}
- {id: 7, label: ARM_A, length: 0.09991322689476417, volume: 0.0833984257645857, height: 0.7081618655692729}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
