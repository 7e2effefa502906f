id: syn-1219
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+kick_r+arm_on_body_l+walk_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: kick_r
  left_arm_pose: arm_on_body_l
  right_arm_pose: walk_r
nodes:
- {id: 0, label: UNLABELED, length: 0.023910867058846104, volume: 0.003530138557938399,
  height: 0.5270270270270271}
- {id: 1, label: ARM_A, length: 0.18831573535224505, volume: 0.12346659606389551,
  height: 0.7066874566874566}
- {id: 2, label: UNLABELED, length: 0.02470315040801154, volume: 0.0006177742476392198,
  height: 0.5337837837837838}
- {id: 3, label: LEG_B, length: 0.2722790692916843, volume: 0.2553172712028947, height: 0.41441441441441446}
- {id: 4, label: BODY_ARM, length: 0.08906802849989941, volume: 0.19539316918189037,
  height: 0.6624624624624624}
- {id: 5, label: HEAD_UPARM, length: 0.1170760040864145, volume: 0.19742299885270495,
  height: 0.8848848848848848}
- {id: 6, label: LEG_A, length: 0.2846471453028991, volume: 0.22425205189303676, height: 0.2652538902538902}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
