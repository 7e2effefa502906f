id: syn-2714
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.1818181075614235, volume: 0.09685587676725049, height: 0.7522865853658538}
- {id: 1, label: BODY, length: 0.08270780763118116, volume: 0.16670183583034398, height: 0.6829268292682926}
- {id: 2, label: UNLABELED, length: 0.013320623055682353, volume: 0.009601181683899559,
  height: 0.7926829268292683}
- {id: 3, label: HEAD_UPARM, length: 0.08136215143751944, volume: 0.14760497995357674,
  height: 0.9024390243902439}
- {id: 4, label: LEG_B, length: 0.2531702009773379, volume: 0.255433635788141, height: 0.4124661246612466}
- {id: 5, label: ARM_A, length: 0.11461013362664832, volume: 0.08809875501160583,
  height: 0.7253193960511032}
- {id: 6, label: LEG_A, length: 0.2730109757102073, volume: 0.23570373496518254, height: 0.27059364933271973}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 5]
- [4, 6]
