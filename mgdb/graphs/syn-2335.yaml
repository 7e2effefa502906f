id: syn-2335
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: rest+walk_l+rest+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: walk_l
  left_arm_pose: rest
  right_arm_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.1937659274689518, volume: 0.11728070833645982, height: 0.799786628733997}
- {id: 1, label: LEG_B, length: 0.23888778840245814, volume: 0.23321077511818114,
  height: 0.28289473684210525}
- {id: 2, label: LOWBODY, length: 0.07467555489650658, volume: 0.18751406918286187,
  height: 0.6644736842105263}
- {id: 3, label: BODY, length: 0.012965598472380595, volume: 0.012380880918436258,
  height: 0.7763157894736842}
- {id: 4, label: HEAD, length: 0.07959082898525122, volume: 0.12756059128085842, height: 0.894736842105263}
- {id: 5, label: LEG_A, length: 0.241008918175161, volume: 0.23140991971186312, height: 0.2673572228443448}
- {id: 6, label: ARM_A, length: 0.15910538359929075, volume: 0.0906430554513394, height: 0.7368421052631579}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
