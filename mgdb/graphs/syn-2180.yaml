id: syn-2180
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: legs_together~1-2
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 2
  pose: legs_together
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1929617722751454, volume: 0.09787915776624963, height: 0.8283279220779219}
- {id: 1, label: LEG_A, length: 0.14041522062336215, volume: 0.06797375648458957,
  height: 0.11970638057594574}
- {id: 2, label: BODY_LEGS, length: 0.21202293344963113, volume: 0.5033567287152885,
  height: 0.5064935064935066}
- {id: 3, label: LEG_B, length: 0.12648990037009716, volume: 0.06240463838877022,
  height: 0.1263282172373081}
- {id: 4, label: UNLABELED, length: 0.014728498411050088, volume: 0.006026853829722307,
  height: 0.7662337662337662}
- {id: 5, label: HEAD, length: 0.11074059989938155, volume: 0.13030210558437597, height: 0.8896103896103894}
- {id: 6, label: ARM_A, length: 0.20264107497133263, volume: 0.132056759231004, height: 0.828113063407181}
edges:
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
