id: syn-0932
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: legs_together_a~1-1
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 1
  pose: legs_together_a
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.02990581246635908, volume: 0.0015273004963726612,
  height: 0.5802816901408451}
- {id: 1, label: ARM_B, length: 0.16092872740434638, volume: 0.08667430316914852,
  height: 0.7337636932707355}
- {id: 2, label: HEAD, length: 0.08517312137919754, volume: 0.13678885070637647, height: 0.9077800134138162}
- {id: 3, label: BODY, length: 0.02391447686866335, volume: 0.01947308132875143, height: 0.7828638497652582}
- {id: 4, label: BODY_LEGS, length: 0.1633126389325266, volume: 0.4100801832760595,
  height: 0.5845070422535211}
- {id: 5, label: ARM_A, length: 0.18787138493777608, volume: 0.13554791905307367,
  height: 0.7746478873239434}
- {id: 6, label: LEG_A, length: 0.18904417900843803, volume: 0.11349751813669338,
  height: 0.1976374375283962}
- {id: 7, label: LEG_B, length: 0.15984965900269282, volume: 0.09641084383352425,
  height: 0.24882629107981222}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [4, 7]
- [6, 7]
