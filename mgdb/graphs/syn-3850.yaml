id: syn-3850
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:270
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 270
nodes:
- {id: 0, label: LEG_A, length: 0.20545932384251792, volume: 0.14464662447257381,
  height: 0.22421584263689529}
- {id: 1, label: ARM_A, length: 0.1196700505545598, volume: 0.0779272151898734, height: 0.6881578947368421}
- {id: 2, label: BODY_LEGS, length: 0.16413097614893157, volume: 0.3685390295358649,
  height: 0.6115047233468285}
- {id: 3, label: HEAD_UPARM, length: 0.09473765153337038, volume: 0.14728375527426157,
  height: 0.9078947368421051}
- {id: 4, label: LEG_B, length: 0.2147119206603814, volume: 0.13317510548523206, height: 0.20553118908382068}
- {id: 5, label: BODY, length: 0.018381748451913333, volume: 0.018459915611814343,
  height: 0.7960526315789473}
- {id: 6, label: ARM_B, length: 0.18290832880832553, volume: 0.10996835443037972,
  height: 0.7862976406533577}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 4]
- [2, 5]
- [3, 5]
- [3, 6]
- [5, 6]
