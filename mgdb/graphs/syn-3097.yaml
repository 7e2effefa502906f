id: syn-3097
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.10367335574137662, volume: 0.09329858525688756,
  height: 0.6866554054054054}
- {id: 1, label: LEG_B, length: 0.3102953492211634, volume: 0.24214445271779597, height: 0.2594594594594595}
- {id: 2, label: BODY, length: 0.0761362706392662, volume: 0.1086373790022338, height: 0.6158301158301158}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.11893774397930945, volume: 0.23358153387937453,
  height: 0.8642213642213642}
- {id: 4, label: LEG_A, length: 0.2828653931793157, volume: 0.2321667907669397, height: 0.27544565842438196}
- {id: 5, label: ARM_A, length: 0.1080918872395686, volume: 0.09017125837676843, height: 0.6875993640699523}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
