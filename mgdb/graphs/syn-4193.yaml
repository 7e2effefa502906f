id: syn-4193
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:660
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 660
nodes:
- {id: 0, label: ARM_A, length: 0.16718938565510572, volume: 0.09208422174840085,
  height: 0.6655610834715314}
- {id: 1, label: BODY, length: 0.017943984753370355, volume: 0.01745735607675906,
  height: 0.7744610281923715}
- {id: 2, label: HEAD, length: 0.08901796072644777, volume: 0.12300106609808102, height: 0.8955223880597014}
- {id: 3, label: LOWBODY, length: 0.08045676778001198, volume: 0.19442963752665246,
  height: 0.6349502487562191}
- {id: 4, label: LEG_A, length: 0.24625005592041677, volume: 0.2273454157782516, height: 0.25223880597014925}
- {id: 5, label: ARM_B, length: 0.17066682327158503, volume: 0.0968816631130064, height: 0.6366316565321541}
- {id: 6, label: LEG_B, length: 0.2284750218930624, volume: 0.24880063965884863, height: 0.29457973291437545}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
