id: syn-4653
topology: ARM+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:285
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 285
nodes:
- {id: 0, label: ARM_A, length: 0.2327286248225878, volume: 0.12110476465909914, height: 0.6795791487326638}
- {id: 1, label: BODY_LEGS, length: 0.23306006655772302, volume: 0.47364615718313935,
  height: 0.555103884372177}
- {id: 2, label: HEAD_UPARM, length: 0.13563850579792686, volume: 0.20808329115754465,
  height: 0.8845528455284551}
- {id: 3, label: LEG_B, length: 0.20387156325665762, volume: 0.10093268744125516,
  height: 0.1500369549150037}
- {id: 4, label: LEG_A, length: 0.19470123956510466, volume: 0.09623309955896175,
  height: 0.20262664165103197}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
