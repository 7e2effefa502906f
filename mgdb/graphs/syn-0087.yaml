id: syn-0087
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: hand_on_belly_l~1-1
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: forearm_on_body
  seed: 1
  index: 1
  pose: hand_on_belly_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.19993316858613736, volume: 0.1100551808706315, height: 0.7229341581970836}
- {id: 1, label: BODY, length: 0.028475088923941756, volume: 0.03969957081545064,
  height: 0.7328767123287672}
- {id: 2, label: HEAD_UPARM, length: 0.1043729806560414, volume: 0.16354996934396074,
  height: 0.8835616438356165}
- {id: 3, label: LEG_B, length: 0.28987661147689053, volume: 0.2443286327406499, height: 0.28141751042287066}
- {id: 4, label: LOWBODY, length: 0.05361743563666528, volume: 0.11802575107296136,
  height: 0.636986301369863}
- {id: 5, label: ARM_A, length: 0.057193908567735006, volume: 0.08323114653586755,
  height: 0.7315068493150684}
- {id: 6, label: LEG_A, length: 0.2665308061525888, volume: 0.24110974862047818, height: 0.3184096224523889}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
