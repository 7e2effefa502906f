id: syn-2998
topology: BODY+HEAD_BODY_ARMS+HEAD_UPARM+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: variant
  name: upper_arms_on_body~1-1
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 1
  pose: upper_arms_on_body
  jitter_deg: 10.0
nodes:
- {id: 0, label: HEAD_BODY_ARMS, length: 0.1818500413574075, volume: 0.12378231890427013,
  height: 0.7268709038256363}
- {id: 1, label: LEG_B, length: 0.29481516096289173, volume: 0.23394125833150226,
  height: 0.2627533193570929}
- {id: 2, label: HEAD_UPARM, length: 0.14284958291553976, volume: 0.3128250201420933,
  height: 0.8641975308641977}
- {id: 3, label: BODY, length: 0.03350440160986465, volume: 0.04738885226690105, height: 0.612482853223594}
- {id: 4, label: LOWARM_A, length: 0.035162992573393975, volume: 0.047828316120999054,
  height: 0.6907701352145798}
- {id: 5, label: LEG_A, length: 0.31181782058090246, volume: 0.23423423423423423,
  height: 0.2792022792022792}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 4]
- [3, 4]
- [3, 5]
