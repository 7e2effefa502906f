id: syn-1806
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+squat
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.18125760406208435, volume: 0.09260940621027781,
  height: 0.5192640692640692}
- {id: 1, label: LEG_B, length: 0.22620788711005704, volume: 0.27047394225531135,
  height: 0.19987329743427304}
- {id: 2, label: HEAD, length: 0.07995542992168168, volume: 0.10995097149082984, height: 0.6935876623376624}
- {id: 3, label: BODY, length: 0.06961867202765161, volume: 0.17332485927001995, height: 0.4688311688311688}
- {id: 4, label: LEG_A, length: 0.22247438045886533, volume: 0.24931904848374795,
  height: 0.1954236239950526}
- {id: 5, label: ARM_A, length: 0.1954645698434093, volume: 0.10341383693481024, height: 0.7669552669552668}
- {id: 6, label: UNLABELED, length: 0.025021456576250767, volume: 0.0009079353550027237,
  height: 0.985930735930736}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [5, 6]
