id: syn-2274
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.2007281435867852, volume: 0.1072206777368698, height: 0.7001897533206831}
- {id: 1, label: LOWBODY, length: 0.08078724595829058, volume: 0.1547073408971373,
  height: 0.603318250377074}
- {id: 2, label: LEG_B, length: 0.24427225465636296, volume: 0.24291832594484938,
  height: 0.27273965141612205}
- {id: 3, label: BODY, length: 0.02087924983898894, volume: 0.02396874295589451, height: 0.7267156862745099}
- {id: 4, label: HEAD_UPARM, length: 0.10373798479442733, volume: 0.16530167555789319,
  height: 0.8750000000000002}
- {id: 5, label: LEG_A, length: 0.25109592536112224, volume: 0.21947554286572996,
  height: 0.25428921568627455}
- {id: 6, label: ARM_A, length: 0.09849919580402287, volume: 0.08640769404162597,
  height: 0.6807598039215687}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 5]
- [3, 4]
- [3, 6]
