id: syn-0239
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: head_on_shoulder_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: head_on_shoulder
nodes:
- {id: 0, label: ARM_A, length: 0.18609389389832748, volume: 0.1187854808188543, height: 0.8085387323943661}
- {id: 1, label: LEG_B, length: 0.25639296920351246, volume: 0.23817306038190267,
  height: 0.2639314145744029}
- {id: 2, label: BODY, length: 0.07789874458847712, volume: 0.20196112162394633, height: 0.6901408450704225}
- {id: 3, label: HEAD_UPARM, length: 0.22652867980306365, volume: 0.2141751247204542,
  height: 0.9480214621059692}
- {id: 4, label: LEG_A, length: 0.2530857125066193, volume: 0.22690521245484263, height: 0.2639314145744029}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
