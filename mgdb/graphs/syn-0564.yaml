id: syn-0564
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+legs_together
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.23780383894834559, volume: 0.10730825708799278,
  height: 0.8558823529411763}
- {id: 1, label: HEAD, length: 0.1503330820013315, volume: 0.1304642494069807, height: 0.9192546583850933}
- {id: 2, label: BODY_LEGS, length: 0.3656946681460601, volume: 0.6565006212583306,
  height: 0.36530612244897953}
- {id: 3, label: ARM_A, length: 0.2461684109042627, volume: 0.10572687224669607, height: 0.8554621848739495}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
