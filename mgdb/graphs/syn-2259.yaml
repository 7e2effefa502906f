id: syn-2259
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: UNLABELED, length: 0.02069833985041915, volume: 0.0006160480517480363,
  height: 0.3950617283950617}
- {id: 1, label: UNLABELED, length: 0.022494295197101225, volume: 0.0014631141229015864,
  height: 0.391358024691358}
- {id: 2, label: ARM_B, length: 0.1726292941698751, volume: 0.09772062220853225, height: 0.564914376742334}
- {id: 3, label: BODY, length: 0.08818518893855377, volume: 0.1912829200677653, height: 0.5185185185185185}
- {id: 4, label: UNLABELED, length: 0.012898917334894398, volume: 0.007084552595102418,
  height: 0.6296296296296297}
- {id: 5, label: HEAD, length: 0.08238725790351055, volume: 0.12282458031726474, height: 0.7337962962962963}
- {id: 6, label: ARM_A, length: 0.18076149494193758, volume: 0.1015709225319575, height: 0.8314043209876544}
- {id: 7, label: LEG_B, length: 0.20367579667290184, volume: 0.23533035576774988,
  height: 0.22873799725651578}
- {id: 8, label: LEG_A, length: 0.2162694149908063, volume: 0.24210688433697827, height: 0.22310405643738976}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 7]
- [3, 8]
- [4, 5]
- [4, 6]
- [5, 6]
- [7, 8]
