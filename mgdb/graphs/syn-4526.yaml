id: syn-4526
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_03:195
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_03.bvh
  frame: 195
nodes:
- {id: 0, label: ARM_A, length: 0.1920824872407253, volume: 0.09082125603864734, height: 0.8689196108550946}
- {id: 1, label: HEAD, length: 0.07695394546924181, volume: 0.1266578831796223, height: 0.9206349206349206}
- {id: 2, label: BODY, length: 0.0238635763566727, volume: 0.026701800614844094, height: 0.8174603174603174}
- {id: 3, label: LOWBODY, length: 0.09288458421796916, volume: 0.22933684672815105,
  height: 0.6975986975986975}
- {id: 4, label: ARM_B, length: 0.1510257297864603, volume: 0.10188844971453667, height: 0.715007215007215}
- {id: 5, label: LEG_A, length: 0.23955161739826605, volume: 0.20711462450592882,
  height: 0.313639035861258}
- {id: 6, label: LEG_B, length: 0.2236380595306647, volume: 0.21747913921826964, height: 0.2937900306321358}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
