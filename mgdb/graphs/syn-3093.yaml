id: syn-3093
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.10128730394760516, volume: 0.07680297397769516,
  height: 0.7082521117608837}
- {id: 1, label: LEG_B, length: 0.2687087304746739, volume: 0.23762081784386618, height: 0.2780349794238683}
- {id: 2, label: LOWBODY, length: 0.06841588260546635, volume: 0.10676579925650558,
  height: 0.6419753086419754}
- {id: 3, label: UNLABELED, length: 0.014660999440506852, volume: 0.004907063197026022,
  height: 0.7297668038408779}
- {id: 4, label: BODY, length: 0.04313518073800734, volume: 0.0337546468401487, height: 0.7700045724737082}
- {id: 5, label: HEAD_BODY_UPARMS, length: 0.10589597066234371, volume: 0.2146468401486989,
  height: 0.8761512835586911}
- {id: 6, label: LEG_A, length: 0.28527087061652173, volume: 0.24163568773234204,
  height: 0.2730573710965868}
- {id: 7, label: ARM_A, length: 0.11262506151487486, volume: 0.08386617100371747,
  height: 0.7106995884773661}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 6]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 7]
- [5, 7]
