id: syn-0217
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: arm_on_body_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
nodes:
- {id: 0, label: LEG_B, length: 0.28348038022839755, volume: 0.23895789154801575,
  height: 0.2621254247760272}
- {id: 1, label: BODY_ARM, length: 0.0916146640029855, volume: 0.20545289306270825,
  height: 0.6742263170328372}
- {id: 2, label: HEAD_UPARM, length: 0.11354915626827876, volume: 0.19382005452893064,
  height: 0.8855421686746988}
- {id: 3, label: LEG_A, length: 0.28873965758882186, volume: 0.2466525295365041, height: 0.2676365840721376}
- {id: 4, label: ARM_A, length: 0.22261614191151652, volume: 0.11511663132384126,
  height: 0.8481293595434368}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
