id: syn-4516
topology: BODY+HEAD_BODY_ARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 02_01:15
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 02_01.bvh
  frame: 15
nodes:
- {id: 0, label: LOWARM_A, length: 0.15276848657879621, volume: 0.09207574261868438,
  height: 0.6064814814814814}
- {id: 1, label: BODY, length: 0.02863932009324835, volume: 0.03697388495019295, height: 0.5694444444444444}
- {id: 2, label: HEAD_BODY_ARMS, length: 0.21206229508184368, volume: 0.39378982320739475,
  height: 0.798611111111111}
- {id: 3, label: LEG_B, length: 0.309121289121639, volume: 0.23117652337790542, height: 0.2632275132275132}
- {id: 4, label: LEG_A, length: 0.2974086091244728, volume: 0.2459840258458225, height: 0.2592592592592593}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
