id: syn-4262
topology: ARM*2+BODY+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:270
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 270
nodes:
- {id: 0, label: ARM_B, length: 0.10600222618440751, volume: 0.07203676172455736,
  height: 0.7010995370370372}
- {id: 1, label: HEAD_UPARMS_BODY, length: 0.09880840391749844, volume: 0.18989052574672252,
  height: 0.9024691358024692}
- {id: 2, label: LOWBODY, length: 0.05861429241337617, volume: 0.11650223003108527,
  height: 0.6606481481481481}
- {id: 3, label: LEG_B, length: 0.2786574620244607, volume: 0.2467901067711853, height: 0.3013285024154589}
- {id: 4, label: BODY, length: 0.03345584200336144, volume: 0.04973645087173942, height: 0.764814814814815}
- {id: 5, label: LEG_A, length: 0.266946192793513, volume: 0.21773212596296795, height: 0.29228395061728385}
- {id: 6, label: ARM_A, length: 0.15751558066338261, volume: 0.10731179889174211,
  height: 0.7214506172839507}
edges:
- [0, 2]
- [0, 4]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [4, 6]
