id: syn-4555
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:15
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 15
nodes:
- {id: 0, label: BODY_LEGS, length: 0.11333148097935491, volume: 0.289809189697955,
  height: 0.6232876712328766}
- {id: 1, label: ARM_B, length: 0.19428682016508966, volume: 0.1298023444853256, height: 0.7951728636660144}
- {id: 2, label: LEG_A, length: 0.21790165739327078, volume: 0.18199709078463253,
  height: 0.22722903148281665}
- {id: 3, label: HEAD, length: 0.08451726239723877, volume: 0.11919226490972876, height: 0.9168949771689497}
- {id: 4, label: LEG_B, length: 0.21974082615619173, volume: 0.17840335415418843,
  height: 0.25140247879973904}
- {id: 5, label: BODY, length: 0.029802296336939312, volume: 0.03901771198767862,
  height: 0.793607305936073}
- {id: 6, label: ARM_A, length: 0.14041965657191485, volume: 0.061778043980491144,
  height: 0.815595363540569}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 5]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
