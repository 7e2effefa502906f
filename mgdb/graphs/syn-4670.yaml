id: syn-4670
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:645
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 645
nodes:
- {id: 0, label: BODY_ARM, length: 0.10627450964858282, volume: 0.22365400281418943,
  height: 0.6745098039215687}
- {id: 1, label: LEG_B, length: 0.30583299129001434, volume: 0.2626083092646079, height: 0.27065972222222223}
- {id: 2, label: HEAD_UPARM, length: 0.11324329653991044, volume: 0.1746278604754499,
  height: 0.8875000000000001}
- {id: 3, label: LEG_A, length: 0.2871911910681757, volume: 0.234762645338073, height: 0.2641156462585034}
- {id: 4, label: ARM_A, length: 0.1874580114533167, volume: 0.10434718210767978, height: 0.6699074074074074}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [2, 4]
