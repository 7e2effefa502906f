id: syn-0198
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+squat
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.11994906798003356, volume: 0.09484216459977453,
  height: 0.6346749226006192}
- {id: 1, label: LEG_B, length: 0.2937940831694431, volume: 0.2556369785794814, height: 0.24921277552856494}
- {id: 2, label: BODY, length: 0.07758869623393563, volume: 0.12443630214205186, height: 0.5802968960863697}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.10832869713922026, volume: 0.18883878241262686,
  height: 0.8586171310629516}
- {id: 4, label: LEG_A, length: 0.2850385358336591, volume: 0.2430947012401353, height: 0.24921277552856494}
- {id: 5, label: ARM_A, length: 0.11530091964370826, volume: 0.09315107102593011,
  height: 0.6346749226006192}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
