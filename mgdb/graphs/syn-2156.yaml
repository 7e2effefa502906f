id: syn-2156
topology: ARM+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_on_body_r~1-2
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
  seed: 1
  index: 2
  pose: arm_on_body_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.11384513411403925, volume: 0.2010221465076661,
  height: 0.8879142300194931}
- {id: 1, label: LEG_B, length: 0.26584966309961433, volume: 0.2144184605854112, height: 0.28990158322635856}
- {id: 2, label: LOWARM_A, length: 0.09929054289593015, volume: 0.20040266377574725,
  height: 0.6644736842105263}
- {id: 3, label: ARM_A, length: 0.21236067628248148, volume: 0.12381911104227969,
  height: 0.8427905701754386}
- {id: 4, label: LEG_A, length: 0.30865398360793467, volume: 0.2603376180888958, height: 0.27166666666666667}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
