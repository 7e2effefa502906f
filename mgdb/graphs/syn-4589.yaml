id: syn-4589
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2535
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2535
nodes:
- {id: 0, label: ARM_A, length: 0.1522176585478095, volume: 0.08856997282608695, height: 0.6566416040100252}
- {id: 1, label: HEAD_UPARM, length: 0.09490666161337748, volume: 0.13969089673913043,
  height: 0.8807017543859649}
- {id: 2, label: BODY_LEGS, length: 0.159745482477083, volume: 0.35054347826086957,
  height: 0.5988529014844804}
- {id: 3, label: LEG_A, length: 0.20074468577867227, volume: 0.14911684782608697,
  height: 0.21065922381711855}
- {id: 4, label: ARM_B, length: 0.19791466973697378, volume: 0.1253396739130435, height: 0.8994057724957557}
- {id: 5, label: LEG_B, length: 0.19447084184608393, volume: 0.14673913043478262,
  height: 0.2172423245614035}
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
