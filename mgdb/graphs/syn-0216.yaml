id: syn-0216
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: arm_on_body_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
nodes:
- {id: 0, label: ARM_A, length: 0.22138599038834117, volume: 0.1119212541013489, height: 0.7248995983935742}
- {id: 1, label: LEG_B, length: 0.2923501092123674, volume: 0.252582330781383, height: 0.2676365840721376}
- {id: 2, label: BODY_ARM, length: 0.08533768336074864, volume: 0.201543322396403,
  height: 0.6742263170328372}
- {id: 3, label: HEAD_UPARMS_BODY, length: 0.11479218166330799, volume: 0.19729007169765467,
  height: 0.8855421686746988}
- {id: 4, label: LEG_A, length: 0.2861340353752348, volume: 0.23666302102321063, height: 0.2621254247760272}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
