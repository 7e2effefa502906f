id: syn-4559
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:15
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 15
nodes:
- {id: 0, label: LEG_A, length: 0.3158022641082665, volume: 0.2524271844660194, height: 0.2656660412757973}
- {id: 1, label: LEG_B, length: 0.2860940453835094, volume: 0.22258840295715684, height: 0.2773175542406311}
- {id: 2, label: BODY, length: 0.042044869251529546, volume: 0.05602565244499866,
  height: 0.6076923076923078}
- {id: 3, label: HEAD_BODY_ARMS, length: 0.18626409162321653, volume: 0.3813129063863899,
  height: 0.8230769230769232}
- {id: 4, label: ARM_A, length: 0.16979472963347803, volume: 0.0876458537454351, height: 0.5734265734265734}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
