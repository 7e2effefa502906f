id: syn-4074
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 02_01:60
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 02_01.bvh
  frame: 60
nodes:
- {id: 0, label: HEAD_UPARMS_BODY, length: 0.1334522223999763, volume: 0.21589870774050382,
  height: 0.8733333333333334}
- {id: 1, label: LEG_B, length: 0.30627662034440006, volume: 0.2541443675760344, height: 0.251111111111111}
- {id: 2, label: BODY_ARM, length: 0.08924090081662188, volume: 0.1908367053909411,
  height: 0.6527407407407407}
- {id: 3, label: ARM_A, length: 0.15099407747039317, volume: 0.11813079232476176,
  height: 0.6857142857142858}
- {id: 4, label: LEG_A, length: 0.32003617896860864, volume: 0.22098942696775875,
  height: 0.25520987654320976}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
