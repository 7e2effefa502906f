id: syn-0413
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: arm_on_body_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
nodes:
- {id: 0, label: ARM_A, length: 0.17962228297525248, volume: 0.10603680430879713,
  height: 0.7562162162162162}
- {id: 1, label: LEG_B, length: 0.310231825485934, volume: 0.25740574506283664, height: 0.2723787617404637}
- {id: 2, label: BODY_ARM, length: 0.0946604729410947, volume: 0.22744614003590663,
  height: 0.6818693693693695}
- {id: 3, label: HEAD_UPARM, length: 0.1049106162437555, volume: 0.1789721723518851,
  height: 0.891891891891892}
- {id: 4, label: LEG_A, length: 0.31057480235396334, volume: 0.2301391382405745, height: 0.26596161378770067}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
