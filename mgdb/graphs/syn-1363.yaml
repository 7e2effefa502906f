id: syn-1363
topology: BODY+HEAD_BODY_ARMS+LEG*2+LOWARM*2/c3
provenance:
  kind: synthetic
  unit: variant
  name: upper_arms_on_body~1-1
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 1
  pose: upper_arms_on_body
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.029379391692677913, volume: 0.004360092331367017,
  height: 0.7056277056277056}
- {id: 1, label: LOWARM_B, length: 0.04397137942569836, volume: 0.05206463195691202,
  height: 0.6938775510204083}
- {id: 2, label: UNLABELED, length: 0.03570805160103546, volume: 0.006924852526288792,
  height: 0.7121212121212122}
- {id: 3, label: UNLABELED, length: 0.03296919215076646, volume: 0.007694280584765323,
  height: 0.6874458874458874}
- {id: 4, label: LOWARM_A, length: 0.08797704280435815, volume: 0.04398563734290843,
  height: 0.7487512487512488}
- {id: 5, label: LEG_B, length: 0.2897039312722933, volume: 0.23608617594254935, height: 0.2701298701298701}
- {id: 6, label: BODY, length: 0.043856873620286126, volume: 0.09989740959220313,
  height: 0.6428571428571428}
- {id: 7, label: UNLABELED, length: 0.011246808710666995, volume: 0.007822518594511413,
  height: 0.7142857142857143}
- {id: 8, label: HEAD_BODY_ARMS, length: 0.1317996324716828, volume: 0.3117466016927417,
  height: 0.8636363636363635}
- {id: 9, label: LEG_A, length: 0.2784729607500316, volume: 0.22852013336753013, height: 0.2927724449463579}
- {id: 10, label: UNLABELED, length: 0.014914735500502893, volume: 0.000897666068222621,
  height: 0.7142857142857143}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 6]
- [1, 7]
- [2, 3]
- [2, 4]
- [2, 10]
- [4, 7]
- [4, 8]
- [4, 10]
- [5, 6]
- [5, 9]
- [6, 7]
- [6, 9]
- [7, 8]
