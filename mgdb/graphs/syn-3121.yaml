id: syn-3121
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+walk_r+t_pose+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: walk_r
  left_arm_pose: t_pose
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: UNLABELED, length: 0.026899962710676517, volume: 0.0025110333282605383,
  height: 0.9197530864197532}
- {id: 1, label: ARM_B, length: 0.15395087934295518, volume: 0.09709328869274082,
  height: 0.870967741935484}
- {id: 2, label: UNLABELED, length: 0.01898484312682074, volume: 0.001065286866534774,
  height: 0.9135802469135803}
- {id: 3, label: LEG_B, length: 0.23781152801725236, volume: 0.2460051742504946, height: 0.26699588477366254}
- {id: 4, label: BODY, length: 0.08051374581109834, volume: 0.20171967737026328, height: 0.6730681298582534}
- {id: 5, label: HEAD, length: 0.075811047173131, volume: 0.11512707350479379, height: 0.9005083514887436}
- {id: 6, label: ARM_A, length: 0.17208283183505504, volume: 0.10424592908233145,
  height: 0.8437296946068876}
- {id: 7, label: LEG_A, length: 0.23394516198301096, volume: 0.23223253690458073,
  height: 0.27195517030032396}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [3, 4]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 6]
