id: syn-1633
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+t_pose+upper_arm_on_body_l+t_pose
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: t_pose
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.17126713641808106, volume: 0.09961736376830715,
  height: 0.8480913026367572}
- {id: 1, label: LEG_B, length: 0.2667955986873103, volume: 0.23657474600870823, height: 0.2631857937980387}
- {id: 2, label: LOWBODY, length: 0.07970552394221189, volume: 0.17337379601530542,
  height: 0.6688311688311689}
- {id: 3, label: BODY, length: 0.019809065407750584, volume: 0.019923472753661433,
  height: 0.7857142857142857}
- {id: 4, label: HEAD_UPARM, length: 0.0831234995376835, volume: 0.1485684127193561,
  height: 0.9025974025974025}
- {id: 5, label: LEG_A, length: 0.2629276380680021, volume: 0.22667898139596251, height: 0.2631857937980387}
- {id: 6, label: ARM_A, length: 0.11637153793896064, volume: 0.09526322733869902,
  height: 0.7220779220779221}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
