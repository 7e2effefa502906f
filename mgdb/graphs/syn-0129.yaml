id: syn-0129
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: a_pose
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.1776349176094013, volume: 0.10481628972875498, height: 0.7364893171344782}
- {id: 1, label: LEG_B, length: 0.24115282085525944, volume: 0.24464647982568188,
  height: 0.2683982683982684}
- {id: 2, label: BODY, length: 0.07076231789745104, volume: 0.18761740175820876, height: 0.6696428571428571}
- {id: 3, label: HEAD, length: 0.09206722053591129, volume: 0.12525358779773088, height: 0.901154401154401}
- {id: 4, label: LEG_A, length: 0.2411528208552595, volume: 0.2334510481628973, height: 0.2683982683982684}
- {id: 5, label: ARM_A, length: 0.17722990224671736, volume: 0.10421519272672627,
  height: 0.7364893171344782}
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
