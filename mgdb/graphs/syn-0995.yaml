id: syn-0995
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+t_pose
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.18344221803905386, volume: 0.10681047229712098,
  height: 0.8049959709911362}
- {id: 1, label: LEG_B, length: 0.2410988729422346, volume: 0.24058450030442727, height: 0.2567004169148302}
- {id: 2, label: BODY, length: 0.0775426897663385, volume: 0.2032704183700096, height: 0.6720386784850927}
- {id: 3, label: HEAD, length: 0.07918564329871201, volume: 0.11637818561363834, height: 0.9092465753424657}
- {id: 4, label: LEG_A, length: 0.23798889740496212, volume: 0.22962511959641646,
  height: 0.2567004169148302}
- {id: 5, label: ARM_A, length: 0.18074167854869902, volume: 0.10333130381838741,
  height: 0.8041901692183723}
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
