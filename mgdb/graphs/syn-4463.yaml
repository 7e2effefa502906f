id: syn-4463
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_39:180
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_39.bvh
  frame: 180
nodes:
- {id: 0, label: ARM_B, length: 0.1876205568372112, volume: 0.09724723437098019, height: 0.7914213624894871}
- {id: 1, label: BODY_LEGS, length: 0.18489035771659276, volume: 0.498970928736815,
  height: 0.5674318507890963}
- {id: 2, label: HEAD, length: 0.09606344782278883, volume: 0.11615641883200412, height: 0.8956639566395663}
- {id: 3, label: LEG_B, length: 0.15905908420339734, volume: 0.10972472343709802,
  height: 0.20689655172413798}
- {id: 4, label: ARM_A, length: 0.1979825884812809, volume: 0.08451247748906612, height: 0.8036978756884344}
- {id: 5, label: LEG_A, length: 0.17438396493872899, volume: 0.09338821713403653,
  height: 0.18292682926829273}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
