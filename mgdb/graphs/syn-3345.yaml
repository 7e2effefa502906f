id: syn-3345
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_r~1-2
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: knee_raised_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.12170532206066974, volume: 0.0918191026634094, height: 0.8783999999999996}
- {id: 1, label: LEG_B, length: 0.2137299504717707, volume: 0.2372043138890544, height: 0.4098550724637682}
- {id: 2, label: HEAD, length: 0.17933286432877937, volume: 0.16480962879103855, height: 0.9419819819819818}
- {id: 3, label: BODY, length: 0.06663715493052398, volume: 0.15056902818328072, height: 0.7141666666666667}
- {id: 4, label: LEG_A, length: 0.21910252673429942, volume: 0.25484120836560803,
  height: 0.29414965986394565}
- {id: 5, label: UNLABELED, length: 0.022178959578707413, volume: 0.002145027706607877,
  height: 0.9182222222222222}
- {id: 6, label: ARM_A, length: 0.15728760908788703, volume: 0.0983733539891557, height: 0.8745098039215686}
- {id: 7, label: UNLABELED, length: 0.020025612807362248, volume: 0.00023833641184531966,
  height: 0.9255555555555555}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [0, 6]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
- [5, 7]
