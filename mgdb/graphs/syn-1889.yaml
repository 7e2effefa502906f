id: syn-1889
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+t_pose+t_pose+a_pose
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: t_pose
  left_arm_pose: t_pose
  right_arm_pose: a_pose
nodes:
- {id: 0, label: ARM_B, length: 0.1748425803969896, volume: 0.10484790874524716, height: 0.7356060606060606}
- {id: 1, label: LEG_B, length: 0.24909432179760962, volume: 0.25076045627376425,
  height: 0.26785714285714285}
- {id: 2, label: BODY, length: 0.07217238183899462, volume: 0.17927756653992397, height: 0.6698457792207793}
- {id: 3, label: HEAD, length: 0.0823764842297625, volume: 0.11634980988593156, height: 0.8955309396485867}
- {id: 4, label: LEG_A, length: 0.24523412569983896, volume: 0.2405893536121673, height: 0.26785714285714285}
- {id: 5, label: ARM_A, length: 0.1762801060368048, volume: 0.10817490494296578, height: 0.8419595110771583}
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
