id: syn-4520
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1815
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1815
nodes:
- {id: 0, label: UNLABELED, length: 0.03889278925423907, volume: 0.0015328761597418316,
  height: 0.9365079365079365}
- {id: 1, label: ARM_B, length: 0.15609912552024222, volume: 0.07438483259378782,
  height: 0.7080498866213153}
- {id: 2, label: BODY, length: 0.04257078539345447, volume: 0.04929407018959258, height: 0.5204081632653061}
- {id: 3, label: HEAD, length: 0.06137060599070036, volume: 0.10471964501815248, height: 0.6938775510204082}
- {id: 4, label: LEG_B, length: 0.17870368825772082, volume: 0.11302944735780558,
  height: 0.10680272108843535}
- {id: 5, label: LEG_A, length: 0.15990386766047485, volume: 0.12400161355385236,
  height: 0.14134542705971276}
- {id: 6, label: BODY_LEGS, length: 0.14374468054621947, volume: 0.4087131908027431,
  height: 0.25018896447467875}
- {id: 7, label: ARM_A, length: 0.2187144573769487, volume: 0.12432432432432433, height: 0.7189504373177841}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 6]
- [2, 7]
- [4, 5]
- [4, 6]
- [5, 6]
- [6, 7]
