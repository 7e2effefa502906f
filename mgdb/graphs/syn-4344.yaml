id: syn-4344
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:210
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 210
nodes:
- {id: 0, label: ARM_B, length: 0.1800772543328554, volume: 0.10713324360699866, height: 0.8403201219512196}
- {id: 1, label: LEG_B, length: 0.2317068183370287, volume: 0.25114401076716014, height: 0.2513255567338281}
- {id: 2, label: BODY, length: 0.08067966016434096, volume: 0.1946164199192463, height: 0.6219512195121951}
- {id: 3, label: UNLABELED, length: 0.014377566524065018, volume: 0.005248990578734859,
  height: 0.7317073170731707}
- {id: 4, label: HEAD, length: 0.08371799747489313, volume: 0.11978465679676986, height: 0.8414634146341463}
- {id: 5, label: LEG_A, length: 0.23372095245206598, volume: 0.24858681022880216,
  height: 0.26330376940133027}
- {id: 6, label: ARM_A, length: 0.14960295028172568, volume: 0.07254374158815613,
  height: 0.8096689895470385}
- {id: 7, label: UNLABELED, length: 0.026116800433025035, volume: 0.0009421265141318977,
  height: 0.9487804878048781}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
- [6, 7]
