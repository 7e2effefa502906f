id: syn-4598
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2625
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2625
nodes:
- {id: 0, label: ARM_B, length: 0.12506737045708974, volume: 0.09472430984448248,
  height: 0.676065162907268}
- {id: 1, label: LEG_B, length: 0.27678468364035097, volume: 0.23818736513133418,
  height: 0.2752669717772692}
- {id: 2, label: BODY, length: 0.023832333417875717, volume: 0.01793288191085646,
  height: 0.7445175438596491}
- {id: 3, label: LOWBODY, length: 0.07749582600664544, volume: 0.1451744921497135,
  height: 0.6440620782726045}
- {id: 4, label: HEAD_UPARM, length: 0.10643800929392132, volume: 0.18200758985043528,
  height: 0.8876705653021442}
- {id: 5, label: LEG_A, length: 0.2697225524814493, volume: 0.22538879380906315, height: 0.25765210899589386}
- {id: 6, label: ARM_A, length: 0.12065922470266752, volume: 0.09658456730411488,
  height: 0.7038319482917819}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 6]
