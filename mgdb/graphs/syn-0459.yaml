id: syn-0459
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: kick_r~1-1
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: kick_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.02816759872569391, volume: 0.0014422010206345686,
  height: 0.7408450704225353}
- {id: 1, label: ARM_B, length: 0.1809464997291211, volume: 0.11404481917017974, height: 0.8003018108651911}
- {id: 2, label: LEG_B, length: 0.21626283235533203, volume: 0.25038828489017084,
  height: 0.39149713093375066}
- {id: 3, label: BODY, length: 0.08925600378952328, volume: 0.20102063456844907, height: 0.6696009389671361}
- {id: 4, label: HEAD, length: 0.08217257365957598, volume: 0.12025737741291324, height: 0.9004694835680753}
- {id: 5, label: LEG_A, length: 0.2443083840682016, volume: 0.21588639893499, height: 0.25668741128944206}
- {id: 6, label: ARM_A, length: 0.15888610767255196, volume: 0.09696028400266252,
  height: 0.7556879739978332}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
