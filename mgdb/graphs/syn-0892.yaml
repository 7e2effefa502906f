id: syn-0892
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: kick_r~1-1
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: kick_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.18797032191620935, volume: 0.10516605166051661,
  height: 0.7961904761904761}
- {id: 1, label: BODY, length: 0.07540323553246625, volume: 0.17272887014584432, height: 0.6653061224489798}
- {id: 2, label: HEAD, length: 0.08961131260173041, volume: 0.13038130381303814, height: 0.8919642857142857}
- {id: 3, label: LEG_B, length: 0.208680627513738, volume: 0.2518889474609032, height: 0.39189189189189194}
- {id: 4, label: ARM_A, length: 0.1941052706768478, volume: 0.1156211562115621, height: 0.7255411255411257}
- {id: 5, label: LEG_A, length: 0.24422923175900815, volume: 0.22421367070813567,
  height: 0.26063492063492055}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
