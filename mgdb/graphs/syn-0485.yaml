id: syn-0485
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c2
provenance:
  kind: synthetic
  unit: variant
  name: hands_clasped~1-0
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_clasped
  seed: 1
  index: 0
  pose: hands_clasped
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1411267220341949, volume: 0.09204218600191755, height: 0.8211879975505209}
- {id: 1, label: HEAD_UPARM, length: 0.08975025070257081, volume: 0.1681048258229466,
  height: 0.8934859154929576}
- {id: 2, label: BODY, length: 0.08049031512191883, volume: 0.18365825077234474, height: 0.6629107981220659}
- {id: 3, label: LEG_B, length: 0.25007388848853906, volume: 0.2317034196228827, height: 0.2640845070422535}
- {id: 4, label: ARM_A, length: 0.1366771475040657, volume: 0.10237562586555876, height: 0.8438456827924067}
- {id: 5, label: LEG_A, length: 0.23446286616848958, volume: 0.21689570682859274,
  height: 0.262483994878361}
- {id: 6, label: UNLABELED, length: 0.027787298073335645, volume: 0.000426121231490359,
  height: 0.9211267605633804}
- {id: 7, label: UNLABELED, length: 0.03963151190688558, volume: 0.004793863854266539,
  height: 0.8996478873239437}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 7]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [4, 7]
- [6, 7]
