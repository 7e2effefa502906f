id: syn-1747
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_on_body_l~1-0
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
  seed: 1
  index: 0
  pose: arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.01912607822112029, volume: 0.0011886257657492915,
  height: 0.5133333333333333}
- {id: 1, label: UNLABELED, length: 0.03763874183482618, volume: 0.0034744445460363903,
  height: 0.48666666666666664}
- {id: 2, label: ARM_B, length: 0.1713992620544798, volume: 0.11173082198043338, height: 0.7186458333333333}
- {id: 3, label: HEAD_UPARM, length: 0.08304068425557055, volume: 0.14144646612416567,
  height: 0.9055555555555556}
- {id: 4, label: BODY, length: 0.09165212473079677, volume: 0.23955380817408795, height: 0.6736419753086418}
- {id: 5, label: ARM_A, length: 0.12457825108868803, volume: 0.08740971015817865,
  height: 0.8112698412698411}
- {id: 6, label: LEG_B, length: 0.2413442499087183, volume: 0.21843284264423515, height: 0.2625120772946859}
- {id: 7, label: LEG_A, length: 0.23122060790580015, volume: 0.19676328060711346,
  height: 0.25619753086419744}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [4, 7]
- [6, 7]
