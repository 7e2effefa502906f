id: syn-4075
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 02_01:120
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 02_01.bvh
  frame: 120
nodes:
- {id: 0, label: ARM_A, length: 0.16826093500182807, volume: 0.10596110128820409,
  height: 0.6507936507936507}
- {id: 1, label: LEG_B, length: 0.2859176995287664, volume: 0.21659509977266989, height: 0.26034430685593474}
- {id: 2, label: BODY_ARM, length: 0.10855954920150203, volume: 0.2418540035362465,
  height: 0.636872930990578}
- {id: 3, label: HEAD_UPARMS_BODY, length: 0.13601619695808653, volume: 0.20775448345541803,
  height: 0.8764069264069263}
- {id: 4, label: LEG_A, length: 0.3012456193098169, volume: 0.22783531194746148, height: 0.2618544246451222}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
