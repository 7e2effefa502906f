id: syn-1419
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: wave_r+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: wave_r
  leg_pose: kick_r
nodes:
- {id: 0, label: LEG_B, length: 0.22016441526472694, volume: 0.23684210526315785,
  height: 0.3661706349206349}
- {id: 1, label: ARM_B, length: 0.18539437541420228, volume: 0.09898477157360405,
  height: 0.8325066137566137}
- {id: 2, label: BODY, length: 0.07525142423734107, volume: 0.1944963932674325, height: 0.6308356676003735}
- {id: 3, label: LEG_A, length: 0.2421839629410193, volume: 0.25607801228960725, height: 0.2357936507936508}
- {id: 4, label: HEAD, length: 0.07977748001129278, volume: 0.1104728827144002, height: 0.832983193277311}
- {id: 5, label: ARM_A, length: 0.170899221070047, volume: 0.10192359070264492, height: 0.6808292282430213}
- {id: 6, label: UNLABELED, length: 0.026329121061370586, volume: 0.0012022441891530857,
  height: 0.5261904761904761}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [5, 6]
