id: syn-3797
topology: ARM+BODY+HEAD_BODY_UPARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1440
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1440
nodes:
- {id: 0, label: ARM_A, length: 0.10737635699934184, volume: 0.09808286951144092,
  height: 0.6401833460656988}
- {id: 1, label: LEG_A, length: 0.29364840252205016, volume: 0.23611626468769326,
  height: 0.25727272727272726}
- {id: 2, label: BODY, length: 0.054445403939350316, volume: 0.07755102040816325,
  height: 0.6356421356421357}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.14899444224013175, volume: 0.2842300556586271,
  height: 0.8441558441558442}
- {id: 4, label: LEG_B, length: 0.30464885554943477, volume: 0.21880024737167594,
  height: 0.26384839650145775}
- {id: 5, label: LOWARM_A, length: 0.0908865387496911, volume: 0.08521954236239951,
  height: 0.5859140859140859}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
