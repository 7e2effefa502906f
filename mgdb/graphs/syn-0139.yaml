id: syn-0139
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: wave_r+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: wave_r
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: LEG_B, length: 0.26057566576664826, volume: 0.26269315673289184,
  height: 0.2485782425243073}
- {id: 1, label: ARM_B, length: 0.1953590653092325, volume: 0.10517187007253231, height: 0.8339538346984361}
- {id: 2, label: BODY, length: 0.0757820208099155, volume: 0.18763796909492275, height: 0.6331926863572431}
- {id: 3, label: HEAD, length: 0.07999606219519415, volume: 0.10942920214443393, height: 0.8345991561181435}
- {id: 4, label: LEG_A, length: 0.23651893206944388, volume: 0.2377798801639861, height: 0.41269841269841273}
- {id: 5, label: ARM_A, length: 0.15176825384956572, volume: 0.09728792179123305,
  height: 0.6972573839662446}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
