id: syn-4623
topology: BODY_ARM+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:105
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 105
nodes:
- {id: 0, label: HEAD_BODY_UPARMS, length: 0.1474811156336504, volume: 0.2625456204379562,
  height: 0.8589743589743588}
- {id: 1, label: BODY_ARM, length: 0.16968040098433637, volume: 0.12499999999999999,
  height: 0.6073717948717948}
- {id: 2, label: BODY_ARM, length: 0.07941882954789993, volume: 0.12864963503649635,
  height: 0.641025641025641}
- {id: 3, label: LEG_A, length: 0.2958393454177999, volume: 0.24923965936739656, height: 0.2923634336677815}
- {id: 4, label: LEG_B, length: 0.3075803084163134, volume: 0.23456508515815083, height: 0.25928833071690216}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
