id: syn-0107
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: head_on_shoulder_l~1-0
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: head_on_shoulder
  seed: 1
  index: 0
  pose: head_on_shoulder_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.23888864004322533, volume: 0.2347667527731348, height: 0.2718718718718718}
- {id: 1, label: ARM_B, length: 0.16296633307814962, volume: 0.10241604619358761,
  height: 0.7237237237237236}
- {id: 2, label: LOWBODY, length: 0.07067916102876301, volume: 0.20817504938459203,
  height: 0.675075075075075}
- {id: 3, label: LEG_A, length: 0.24837408939882608, volume: 0.23279136909284306,
  height: 0.27427427427427414}
- {id: 4, label: BODY, length: 0.02643914460177305, volume: 0.0366205743807932, height: 0.7972972972972973}
- {id: 5, label: HEAD, length: 0.07339202924973569, volume: 0.10712657650812948, height: 0.9043659043659044}
- {id: 6, label: ARM_A, length: 0.1792606025995273, volume: 0.07810363166691994, height: 0.9537925021795988}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
