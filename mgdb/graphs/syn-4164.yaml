id: syn-4164
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:960
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 960
nodes:
- {id: 0, label: LEG_A, length: 0.2287469930436743, volume: 0.24440851522500673, height: 0.3557344064386318}
- {id: 1, label: ARM_A, length: 0.16791569569998124, volume: 0.09876044192939909,
  height: 0.8786565547128926}
- {id: 2, label: LEG_B, length: 0.23993648586667773, volume: 0.2266235516033414, height: 0.2545517004465819}
- {id: 3, label: LOWBODY, length: 0.09104021267621912, volume: 0.20883858798167607,
  height: 0.647887323943662}
- {id: 4, label: BODY, length: 0.01597699726761947, volume: 0.012126111560226353,
  height: 0.7762128325508606}
- {id: 5, label: HEAD, length: 0.08838795387545376, volume: 0.11897062786310966, height: 0.9007824726134587}
- {id: 6, label: ARM_B, length: 0.16799566157037432, volume: 0.09027216383724064,
  height: 0.8784976525821597}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
