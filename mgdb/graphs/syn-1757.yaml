id: syn-1757
topology: ARM*2+BODY+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: upper_arm_on_body_l~1-1
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 1
  pose: upper_arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.27444926607429954, volume: 0.25114068441064635,
  height: 0.2745550745550744}
- {id: 1, label: BODY_ARM, length: 0.074882959508767, volume: 0.15893536121673005,
  height: 0.655225726654298}
- {id: 2, label: ARM_B, length: 0.1570198443594248, volume: 0.0903041825095057, height: 0.7286580086580087}
- {id: 3, label: BODY, length: 0.022057492963708302, volume: 0.025665399239543727,
  height: 0.7619047619047619}
- {id: 4, label: LEG_A, length: 0.27565089484254407, volume: 0.23935361216730036,
  height: 0.27340067340067326}
- {id: 5, label: HEAD_UPARM, length: 0.09826433420369066, volume: 0.14534220532319392,
  height: 0.8958492487904253}
- {id: 6, label: ARM_A, length: 0.09767520804756571, volume: 0.08925855513307986,
  height: 0.7291280148423006}
edges:
- [0, 1]
- [0, 4]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [3, 6]
