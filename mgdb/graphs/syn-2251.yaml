id: syn-2251
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.18026455500760363, volume: 0.09883810999225406,
  height: 0.8746438746438747}
- {id: 1, label: LEG_B, length: 0.21497357604325779, volume: 0.25608055770720367,
  height: 0.2764423076923077}
- {id: 2, label: BODY, length: 0.0700810636697793, volume: 0.038419829589465535, height: 0.7700854700854699}
- {id: 3, label: LOWBODY, length: 0.06436690544017239, volume: 0.13841982958946553,
  height: 0.6675213675213676}
- {id: 4, label: HEAD, length: 0.08167393189256525, volume: 0.1300542215336948, height: 0.8903133903133903}
- {id: 5, label: LEG_A, length: 0.19046182510873802, volume: 0.24097598760650657,
  height: 0.4682692307692307}
- {id: 6, label: ARM_A, length: 0.16000547413254038, volume: 0.09550735863671571,
  height: 0.8697916666666666}
- {id: 7, label: UNLABELED, length: 0.019886654893451927, volume: 0.000774593338497289,
  height: 0.9179487179487179}
- {id: 8, label: UNLABELED, length: 0.018286013811891256, volume: 0.0009295120061967466,
  height: 0.8999999999999998}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [6, 7]
- [6, 8]
- [7, 8]
