id: syn-2011
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+squat+lunge_l+upper_arms_on_body
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: squat
  left_arm_pose: lunge_l
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: LEG_B, length: 0.24458232502900082, volume: 0.26677533279000276,
  height: 0.24726775956284155}
- {id: 1, label: ARM_B, length: 0.10777808071722288, volume: 0.09598840894684417,
  height: 0.6338797814207651}
- {id: 2, label: BODY, length: 0.06305604437903208, volume: 0.119532735669655, height: 0.58932324506095}
- {id: 3, label: UNLABELED, length: 0.01306190267028646, volume: 0.005886081680702708,
  height: 0.7049180327868853}
- {id: 4, label: HEAD_UPARM, length: 0.09572320182972194, volume: 0.15919587068731325,
  height: 0.8606557377049181}
- {id: 5, label: LEG_A, length: 0.2440110322310001, volume: 0.2585348184370189, height: 0.2468123861566485}
- {id: 6, label: ARM_A, length: 0.1895492327954932, volume: 0.0923662048356425, height: 0.8251366120218578}
- {id: 7, label: UNLABELED, length: 0.021852989083062054, volume: 0.0010866612333605,
  height: 0.8819672131147541}
- {id: 8, label: UNLABELED, length: 0.020385191265180562, volume: 0.0006338857194602916,
  height: 0.8688524590163935}
edges:
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
- [6, 7]
- [6, 8]
- [7, 8]
