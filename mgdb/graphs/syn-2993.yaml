id: syn-2993
topology: ARM+BODY_ARM+BODY_UPARM+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: arms_on_body~1-0
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arms_on_body
  seed: 1
  index: 0
  pose: arms_on_body
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_A, length: 0.21553195812514184, volume: 0.1932179930795848, height: 0.6775067750677506}
- {id: 1, label: LEG_B, length: 0.28388518885516895, volume: 0.17598615916955018,
  height: 0.2748983739837399}
- {id: 2, label: BODY_UPARM, length: 0.051924820023601354, volume: 0.11391003460207613,
  height: 0.7713245257452574}
- {id: 3, label: HEAD_UPARM, length: 0.10261728337706238, volume: 0.1564705882352941,
  height: 0.9134385461501674}
- {id: 4, label: BODY_ARM, length: 0.059207483357394966, volume: 0.12844290657439444,
  height: 0.6211246612466125}
- {id: 5, label: LEG_A, length: 0.2868332662616307, volume: 0.23197231833910031, height: 0.2812344449975112}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [4, 5]
