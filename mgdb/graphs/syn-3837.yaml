id: syn-3837
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2610
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2610
nodes:
- {id: 0, label: ARM_B, length: 0.14995320002525592, volume: 0.09507815527709598,
  height: 0.7096560846560845}
- {id: 1, label: LEG_B, length: 0.1995765701531953, volume: 0.14261723291564396, height: 0.20654516950813248}
- {id: 2, label: BODY_LEGS, length: 0.17429085750270185, volume: 0.3711406794987728,
  height: 0.5947570947570947}
- {id: 3, label: HEAD, length: 0.08389740506403699, volume: 0.12181888644877922, height: 0.9126984126984127}
- {id: 4, label: BODY, length: 0.032100256465374816, volume: 0.019377341428755974,
  height: 0.7936507936507936}
- {id: 5, label: ARM_A, length: 0.16100900781120514, volume: 0.0974034362485467, height: 0.7149758454106279}
- {id: 6, label: LEG_A, length: 0.19917270297823006, volume: 0.15256426818240537,
  height: 0.20597127739984886}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 6]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [4, 5]
