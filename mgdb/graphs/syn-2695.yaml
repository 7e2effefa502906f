id: syn-2695
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.19619254591370605, volume: 0.09259058950784207,
  height: 0.8853658536585366}
- {id: 1, label: LEG_B, length: 0.24812654147756594, volume: 0.26068144943212546,
  height: 0.2706703482129161}
- {id: 2, label: BODY, length: 0.07245128028955676, volume: 0.19372633856138452, height: 0.6892784552845529}
- {id: 3, label: HEAD, length: 0.07383633031378133, volume: 0.11238507301243916, height: 0.9017216642754663}
- {id: 4, label: LEG_A, length: 0.21635318637249737, volume: 0.24889129259058954,
  height: 0.4588306521363084}
- {id: 5, label: ARM_A, length: 0.1930401156328926, volume: 0.09172525689561925, height: 0.8853658536585366}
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
