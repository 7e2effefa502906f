id: syn-1080
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+knee_raised_l+a_pose+reach_side_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: knee_raised_l
  left_arm_pose: a_pose
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.17651940839894842, volume: 0.10848761291476613,
  height: 0.7781168265039233}
- {id: 1, label: BODY, length: 0.0740840415232428, volume: 0.15758876665772295, height: 0.6765765765765764}
- {id: 2, label: LEG_B, length: 0.24392751091557036, volume: 0.2786870584026474, height: 0.29054054054054046}
- {id: 3, label: HEAD, length: 0.084914908310692, volume: 0.12440747696985961, height: 0.897804054054054}
- {id: 4, label: LEG_A, length: 0.1999993360094552, volume: 0.22108934800107327, height: 0.4512802275960172}
- {id: 5, label: ARM_A, length: 0.15076887046558482, volume: 0.10562561488238978,
  height: 0.7545945945945947}
- {id: 6, label: UNLABELED, length: 0.01850563074831033, volume: 0.0009838118236293713,
  height: 0.6013513513513513}
- {id: 7, label: UNLABELED, length: 0.011916711114374695, volume: 0.0016098738932116988,
  height: 0.608108108108108}
- {id: 8, label: UNLABELED, length: 0.019891979282493432, volume: 0.0006260620695823272,
  height: 0.5743243243243243}
- {id: 9, label: UNLABELED, length: 0.019471603231327926, volume: 0.0008943743851176104,
  height: 0.5743243243243243}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
- [5, 6]
- [5, 7]
- [6, 7]
- [7, 8]
- [7, 9]
- [8, 9]
