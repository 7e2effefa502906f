id: syn-2997
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: upper_arms_on_body~1-0
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 0
  pose: upper_arms_on_body
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.10170445771814984, volume: 0.08057638582561388,
  height: 0.6929698708751794}
- {id: 1, label: BODY, length: 0.058401336603401154, volume: 0.07035730039700044,
  height: 0.6962305986696231}
- {id: 2, label: HEAD_UPARM, length: 0.09648832968047276, volume: 0.17320982208498753,
  height: 0.889602053915276}
- {id: 3, label: LEG_B, length: 0.26425477352776755, volume: 0.2537862079106014, height: 0.27560975609756094}
- {id: 4, label: ARM_A, length: 0.14136942677095427, volume: 0.11858550213203942,
  height: 0.7404878048780488}
- {id: 5, label: LOWBODY, length: 0.04153674008731103, volume: 0.03587707690045582,
  height: 0.6192411924119241}
- {id: 6, label: LOWBODY, length: 0.036658061078674455, volume: 0.052786354947801796,
  height: 0.5975609756097561}
- {id: 7, label: LEG_A, length: 0.25958687453326895, volume: 0.2148213498014998, height: 0.25398686679174487}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 4]
- [3, 6]
- [3, 7]
- [5, 6]
- [6, 7]
