id: syn-4666
topology: ARM*2+BODY_LEGS+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:1185
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 1185
nodes:
- {id: 0, label: ARM_A, length: 0.18120528500516095, volume: 0.1094602590230754, height: 0.5944919278252612}
- {id: 1, label: BODY_LEGS, length: 0.2869963776767629, volume: 0.46584708434685423,
  height: 0.43209876543209874}
- {id: 2, label: UNLABELED, length: 0.020842100862804285, volume: 0.005982512655315232,
  height: 0.7098765432098766}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.16036318414235665, volume: 0.2430477943593452,
  height: 0.8641975308641977}
- {id: 4, label: LEG_A, length: 0.030895536439125695, volume: 0.017355860890145288,
  height: 0.1419753086419753}
- {id: 5, label: ARM_B, length: 0.14318380631921132, volume: 0.08763394911577148,
  height: 0.6206509539842873}
- {id: 6, label: LEG_A, length: 0.05573231817923111, volume: 0.02537637236210637,
  height: 0.1286008230452675}
- {id: 7, label: LEG_B, length: 0.08037380839175688, volume: 0.02465321149168365,
  height: 0.02503429355281209}
- {id: 8, label: LEG_B, length: 0.040407582983590165, volume: 0.02064295575570311,
  height: 0.05212620027434844}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
- [6, 7]
- [6, 8]
- [7, 8]
