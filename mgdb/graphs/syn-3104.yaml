id: syn-3104
topology: ARM_C+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_C, length: 0.2964589880242942, volume: 0.20183286057167793, height: 0.8006571741511503}
- {id: 1, label: LOWBODY, length: 0.09353051264893293, volume: 0.05040366572114336,
  height: 0.7025998731769181}
- {id: 2, label: LOWBODY, length: 0.046580072256967295, volume: 0.08044221397919848,
  height: 0.644578313253012}
- {id: 3, label: LEG_B, length: 0.2456534028150756, volume: 0.24990908429703979, height: 0.2739848282016956}
- {id: 4, label: BODY, length: 0.03867722268179524, volume: 0.05564041021165176, height: 0.7483266398929049}
- {id: 5, label: HEAD, length: 0.06944597883517954, volume: 0.13179140301112807, height: 0.9088855421686748}
- {id: 6, label: LEG_A, length: 0.20965382273775526, volume: 0.22998036220816057,
  height: 0.4680460974332111}
edges:
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 6]
- [4, 5]
