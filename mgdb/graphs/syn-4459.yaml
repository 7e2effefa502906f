id: syn-4459
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_39:330
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_39.bvh
  frame: 330
nodes:
- {id: 0, label: LOWARM_A, length: 0.13115490516527717, volume: 0.05110668987813977,
  height: 0.5907070707070707}
- {id: 1, label: ARM_B, length: 0.030700195930965627, volume: 0.057448395921412584,
  height: 0.7142857142857141}
- {id: 2, label: HEAD_BODY_UPARMS, length: 0.1321310685883101, volume: 0.28040288485451387,
  height: 0.8533333333333334}
- {id: 3, label: BODY, length: 0.026557074619525625, volume: 0.026858990300920173,
  height: 0.6791111111111111}
- {id: 4, label: LOWBODY, length: 0.030859822162925835, volume: 0.02959462820193982,
  height: 0.6137777777777778}
- {id: 5, label: LEG_B, length: 0.2706549709630619, volume: 0.2418552598856006, height: 0.27006802721088435}
- {id: 6, label: LEG_A, length: 0.2733375729952102, volume: 0.2207162397413579, height: 0.2643055555555555}
- {id: 7, label: ARM_A, length: 0.10460438957472339, volume: 0.0920169112161154, height: 0.6020833333333333}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 6]
- [5, 7]
- [6, 7]
