id: syn-4022
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1110
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1110
nodes:
- {id: 0, label: ARM_B, length: 0.19276484443674677, volume: 0.08043801541165338,
  height: 0.8774954627949184}
- {id: 1, label: HEAD, length: 0.06673401021082954, volume: 0.11653372989049614, height: 0.8710526315789473}
- {id: 2, label: BODY, length: 0.03917415472310748, volume: 0.052318507503041775,
  height: 0.7763157894736842}
- {id: 3, label: LOWBODY, length: 0.08560911659034699, volume: 0.17628768419629579,
  height: 0.6572199730094467}
- {id: 4, label: LEG_B, length: 0.27218791861060737, volume: 0.24645126402595646,
  height: 0.27119883040935666}
- {id: 5, label: ARM_A, length: 0.15178430914988983, volume: 0.0892253616330945, height: 0.6655701754385964}
- {id: 6, label: LEG_A, length: 0.19174564627847207, volume: 0.2387454373394619, height: 0.46476104053236533}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
