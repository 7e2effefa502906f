id: syn-3086
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+walk_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.18681988903991553, volume: 0.10094637223974762,
  height: 0.7426697530864198}
- {id: 1, label: BODY, length: 0.03508642264928007, volume: 0.06098843322818086, height: 0.7401528512639624}
- {id: 2, label: HEAD_UPARM, length: 0.09030966984133994, volume: 0.16816884482499625,
  height: 0.888888888888889}
- {id: 3, label: LEG_B, length: 0.2682643636305411, volume: 0.24921135646687698, height: 0.27281529895908985}
- {id: 4, label: LOWBODY, length: 0.05554525830941729, volume: 0.10462670872765509,
  height: 0.6303778526000748}
- {id: 5, label: ARM_A, length: 0.10544134640162238, volume: 0.07976566020730058,
  height: 0.7078189300411523}
- {id: 6, label: LEG_A, length: 0.2585330501278836, volume: 0.2362926243052426, height: 0.2780349794238683}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
