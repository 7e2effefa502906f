id: syn-2454
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+knee_raised_l+reach_side_l+arms_raised
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: knee_raised_l
  left_arm_pose: reach_side_l
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: UNLABELED, length: 0.02228588935175979, volume: 0.0009413241292751803,
  height: 0.9379629629629629}
- {id: 1, label: UNLABELED, length: 0.018628265609920334, volume: 0.0009413241292751803,
  height: 0.9120370370370369}
- {id: 2, label: UNLABELED, length: 0.01754888222275777, volume: 0.0025886413555067456,
  height: 0.9246913580246913}
- {id: 3, label: ARM_B, length: 0.16295345042359055, volume: 0.09938813931597111,
  height: 0.7683862433862434}
- {id: 4, label: BODY, length: 0.0796300679039039, volume: 0.15798556636335107, height: 0.5724867724867724}
- {id: 5, label: HEAD, length: 0.0909966667560496, volume: 0.1279416379039849, height: 0.7549019607843136}
- {id: 6, label: LEG_B, length: 0.22242095892908706, volume: 0.24615625980545966,
  height: 0.23412135539795106}
- {id: 7, label: ARM_A, length: 0.18028896770134845, volume: 0.11797929086915593,
  height: 0.8329749103942652}
- {id: 8, label: LEG_A, length: 0.20524685110158247, volume: 0.24607781612802004,
  height: 0.4056481481481481}
edges:
- [0, 2]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 7]
- [4, 8]
- [5, 7]
- [6, 8]
