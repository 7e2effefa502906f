id: syn-3358
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_on_body_l~1-0
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
  seed: 1
  index: 0
  pose: arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.016196206799305047, volume: 0.002783092711775961,
  height: 0.4876543209876544}
- {id: 1, label: ARM_B, length: 0.1810625580252274, volume: 0.11654200730561838, height: 0.6991181657848327}
- {id: 2, label: UNLABELED, length: 0.02122702748978162, volume: 0.0009856786687539862,
  height: 0.4814814814814815}
- {id: 3, label: HEAD_UPARM, length: 0.08811801129653248, volume: 0.14414101003073,
  height: 0.9005083514887436}
- {id: 4, label: BODY_LEGS, length: 0.10496919455358913, volume: 0.26352409114628633,
  height: 0.6549088771310995}
- {id: 5, label: ARM_A, length: 0.13112055796421335, volume: 0.08981272105293675,
  height: 0.7968106995884774}
- {id: 6, label: LEG_B, length: 0.23350008517150608, volume: 0.19730967704528327,
  height: 0.23432098765432097}
- {id: 7, label: LEG_A, length: 0.2238063586998448, volume: 0.1849017220386154, height: 0.2440843621399177}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [4, 7]
- [6, 7]
