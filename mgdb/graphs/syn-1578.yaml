id: syn-1578
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+t_pose+walk_r+squat
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: t_pose
  left_arm_pose: walk_r
  right_arm_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.019783147575509634, volume: 0.0009430149535228343,
  height: 0.9577922077922079}
- {id: 1, label: ARM_B, length: 0.17760933119560077, volume: 0.09308904755489693,
  height: 0.8896103896103896}
- {id: 2, label: UNLABELED, length: 0.02128884208691665, volume: 0.0013471642193183348,
  height: 0.9714285714285714}
- {id: 3, label: LEG_B, length: 0.23692746310084498, volume: 0.24154654452377744,
  height: 0.2631857937980387}
- {id: 4, label: BODY, length: 0.07839416762599757, volume: 0.2168934393102519, height: 0.6760886172650877}
- {id: 5, label: HEAD, length: 0.078527950422171, volume: 0.12622928735012798, height: 0.9017857142857142}
- {id: 6, label: LEG_A, length: 0.23349252601261838, volume: 0.23305940994207192,
  height: 0.2631857937980387}
- {id: 7, label: ARM_A, length: 0.15397657198034093, volume: 0.08689209214603259,
  height: 0.7056277056277056}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
