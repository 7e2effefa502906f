id: syn-3051
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.17097193819105402, volume: 0.10639578630549285,
  height: 0.706425702811245}
- {id: 1, label: LEG_B, length: 0.2616771541541582, volume: 0.23875094055680962, height: 0.2680154580586497}
- {id: 2, label: LEG_A, length: 0.2365598172851487, volume: 0.24469525959367944, height: 0.46962317354524485}
- {id: 3, label: HEAD, length: 0.08255796252983917, volume: 0.12310007524454476, height: 0.9029057406094968}
- {id: 4, label: BODY, length: 0.09029869145600786, volume: 0.18660647103085026, height: 0.6813922356091031}
- {id: 5, label: ARM_A, length: 0.15793443638379218, volume: 0.10045146726862302,
  height: 0.7120897382633983}
edges:
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 4]
- [3, 4]
- [3, 5]
- [4, 5]
