id: syn-4544
topology: ARM+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:555
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 555
nodes:
- {id: 0, label: ARM_A, length: 0.0998635518948567, volume: 0.09767875296509658, height: 0.7636363636363639}
- {id: 1, label: BODY_LEGS, length: 0.1462862255480708, volume: 0.2999830565909861,
  height: 0.6000000000000001}
- {id: 2, label: HEAD_UPARM, length: 0.1693323136629759, volume: 0.2522026431718062,
  height: 0.8642857142857143}
- {id: 3, label: LEG_A, length: 0.28559673786553125, volume: 0.17765164351067433,
  height: 0.23571428571428574}
- {id: 4, label: LEG_B, length: 0.2989211710285652, volume: 0.17248390376143682, height: 0.22539682539682543}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
