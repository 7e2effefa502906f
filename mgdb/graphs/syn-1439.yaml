id: syn-1439
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.17046152938177514, volume: 0.09803921568627451,
  height: 0.848800505050505}
- {id: 1, label: BODY, length: 0.09385298643506805, volume: 0.21941452637392986, height: 0.6414141414141413}
- {id: 2, label: HEAD, length: 0.07643960250545737, volume: 0.12068489367578017, height: 0.9015151515151514}
- {id: 3, label: UNLABELED, length: 0.014680161724149623, volume: 0.009803921568627453,
  height: 0.7861952861952861}
- {id: 4, label: LEG_B, length: 0.260997962008978, volume: 0.2676056338028169, height: 0.28919631093544135}
- {id: 5, label: ARM_A, length: 0.15980646186911238, volume: 0.08008837337752002,
  height: 0.8519061583577708}
- {id: 6, label: LEG_A, length: 0.2237612960754595, volume: 0.2043634355150511, height: 0.29120473022912047}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
