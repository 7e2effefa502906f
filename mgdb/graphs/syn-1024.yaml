id: syn-1024
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.19731862248923002, volume: 0.1016697263746831, height: 0.7319086935405537}
- {id: 1, label: BODY, length: 0.014209925843443308, volume: 0.021680216802168025,
  height: 0.758998435054773}
- {id: 2, label: LEG_B, length: 0.25830975379270155, volume: 0.24075531077891424,
  height: 0.28169014084507044}
- {id: 3, label: LOWBODY, length: 0.0779070406812915, volume: 0.15106215578284818,
  height: 0.6486096063560852}
- {id: 4, label: HEAD_UPARM, length: 0.09463375171009032, volume: 0.16461229128420318,
  height: 0.8873239436619719}
- {id: 5, label: LEG_A, length: 0.26265525702829784, volume: 0.22877873940029725,
  height: 0.2689158205044218}
- {id: 6, label: ARM_A, length: 0.09496564845494547, volume: 0.0914415595768861, height: 0.7161189358372457}
edges:
- [0, 1]
- [0, 4]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [3, 6]
