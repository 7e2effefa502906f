id: syn-3984
topology: ARM*2+BODY+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:4440
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 4440
nodes:
- {id: 0, label: LEG_B, length: 0.2608954626767862, volume: 0.21059332824038707, height: 0.27209595959595956}
- {id: 1, label: LOWBODY, length: 0.0445519676053545, volume: 0.07932263814616755,
  height: 0.6180555555555555}
- {id: 2, label: ARM_B, length: 0.09903229155180963, volume: 0.09345556404379934,
  height: 0.6299019607843136}
- {id: 3, label: LEG_A, length: 0.279296391897506, volume: 0.242296918767507, height: 0.2691358024691358}
- {id: 4, label: BODY, length: 0.049994574985794425, volume: 0.07550292844410492,
  height: 0.7222222222222221}
- {id: 5, label: HEAD_UPARMS_BODY, length: 0.10677878203903354, volume: 0.19404125286478227,
  height: 0.888888888888889}
- {id: 6, label: ARM_A, length: 0.15945052924371586, volume: 0.10478736949325185,
  height: 0.7094444444444443}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
