id: syn-1983
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: squat+squat+squat+wave_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: squat
  left_arm_pose: squat
  right_arm_pose: wave_r
nodes:
- {id: 0, label: UNLABELED, length: 0.030982112008607586, volume: 0.0019326339039204858,
  height: 0.9841269841269841}
- {id: 1, label: ARM_B, length: 0.16704627275775297, volume: 0.10546659304251793,
  height: 0.7885304659498209}
- {id: 2, label: LEG_B, length: 0.2122695818807814, volume: 0.263022271304988, height: 0.24467673248161054}
- {id: 3, label: LOWBODY, length: 0.053895543608725185, volume: 0.06000368120743604,
  height: 0.5690235690235691}
- {id: 4, label: BODY, length: 0.014873170023047845, volume: 0.011687833609423891,
  height: 0.6049382716049383}
- {id: 5, label: HEAD, length: 0.08166376496609096, volume: 0.12129578501748572, height: 0.7768440709617179}
- {id: 6, label: LOWBODY, length: 0.039639734118409195, volume: 0.07721332597091846,
  height: 0.5165343915343915}
- {id: 7, label: LEG_A, length: 0.2122695818807814, volume: 0.26210196944597824, height: 0.23615950445218742}
- {id: 8, label: ARM_A, length: 0.1873602387558036, volume: 0.09727590649733112, height: 0.7376543209876542}
edges:
- [0, 1]
- [1, 4]
- [1, 5]
- [1, 8]
- [2, 6]
- [2, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 8]
- [5, 8]
- [6, 7]
