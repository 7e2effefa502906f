id: syn-3368
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: variant
  name: upper_arm_on_body_l~1-2
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 2
  pose: upper_arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.017003369449981265, volume: 0.0009035600265044275,
  height: 0.5092592592592593}
- {id: 1, label: UNLABELED, length: 0.017633131782866417, volume: 0.0018673573881091503,
  height: 0.4989711934156379}
- {id: 2, label: UNLABELED, length: 0.015171948568956503, volume: 0.00024094934040118067,
  height: 0.4526748971193416}
- {id: 3, label: ARM_A, length: 0.1685353463608298, volume: 0.12282392626950185, height: 0.6921296296296295}
- {id: 4, label: UNLABELED, length: 0.016628303373871434, volume: 0.0006023733510029518,
  height: 0.46193415637860086}
- {id: 5, label: BODY_ARM, length: 0.06215405401062523, volume: 0.13541352930546355,
  height: 0.6613756613756614}
- {id: 6, label: HEAD_UPARM, length: 0.10504924043831329, volume: 0.18601289078971148,
  height: 0.8820987654320989}
- {id: 7, label: LEG_B, length: 0.2557262587375322, volume: 0.23594964158785617, height: 0.27862503025901714}
- {id: 8, label: LOWARM_A, length: 0.08525931652148454, volume: 0.056442382988976574,
  height: 0.7242798353909465}
- {id: 9, label: LEG_A, length: 0.2568390307555393, volume: 0.2597433889524728, height: 0.29333333333333345}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [3, 5]
- [3, 6]
- [3, 8]
- [5, 6]
- [5, 7]
- [5, 8]
- [5, 9]
- [6, 8]
- [7, 9]
