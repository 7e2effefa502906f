id: syn-4126
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_03:210
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_03.bvh
  frame: 210
nodes:
- {id: 0, label: ARM_A, length: 0.17529681002471972, volume: 0.09925690021231423,
  height: 0.8611111111111112}
- {id: 1, label: HEAD, length: 0.07613825186975023, volume: 0.11093418259023356, height: 0.9154040404040403}
- {id: 2, label: BODY, length: 0.1224645385852161, volume: 0.32683121019108285, height: 0.6674641148325359}
- {id: 3, label: LEG_A, length: 0.2142489087928132, volume: 0.18471337579617836, height: 0.27149877149877144}
- {id: 4, label: ARM_B, length: 0.19173370314247284, volume: 0.0907643312101911, height: 0.75}
- {id: 5, label: LEG_B, length: 0.22011778758502784, volume: 0.18750000000000003,
  height: 0.24553224553224548}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
