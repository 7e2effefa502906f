id: syn-4069
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:2520
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 2520
nodes:
- {id: 0, label: LOWBODY, length: 0.08768381558155589, volume: 0.18463576158940398,
  height: 0.6513157894736842}
- {id: 1, label: ARM_A, length: 0.13336570443904036, volume: 0.10437086092715232,
  height: 0.6744851258581236}
- {id: 2, label: LEG_A, length: 0.27177550084918217, volume: 0.25748344370860926,
  height: 0.26450053705692805}
- {id: 3, label: BODY, length: 0.024672925450284343, volume: 0.025695364238410595,
  height: 0.7763157894736842}
- {id: 4, label: LEG_B, length: 0.23136905658759183, volume: 0.22543046357615895,
  height: 0.2970394736842105}
- {id: 5, label: HEAD, length: 0.0911289944673307, volume: 0.12370860927152318, height: 0.9013157894736841}
- {id: 6, label: ARM_B, length: 0.16000400262501485, volume: 0.07867549668874173,
  height: 0.7031578947368421}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
