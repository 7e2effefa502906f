id: syn-3308
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: upper_arm_on_body_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.19892041684613493, volume: 0.112920608310382, height: 0.7252342704149933}
- {id: 1, label: LEG_B, length: 0.25939624647323156, volume: 0.24895222129086342,
  height: 0.2676365840721376}
- {id: 2, label: BODY, length: 0.08729809555082828, volume: 0.15273619925757395, height: 0.6749350342546658}
- {id: 3, label: HEAD_UPARM, length: 0.0940536904163267, volume: 0.16411208238534308,
  height: 0.8969210174029452}
- {id: 4, label: ARM_A, length: 0.10645069886587843, volume: 0.08968985750209556,
  height: 0.7242302543507362}
- {id: 5, label: LEG_A, length: 0.2538808518476002, volume: 0.23158903125374208, height: 0.2621254247760272}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
