id: syn-1820
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_l+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_l
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.16581155654203708, volume: 0.10724859134753127,
  height: 0.7694805194805193}
- {id: 1, label: LEG_B, length: 0.24387623084421922, volume: 0.23608060357176966,
  height: 0.4005359719645433}
- {id: 2, label: BODY, length: 0.08478766826501696, volume: 0.18823417056632608, height: 0.6820887445887445}
- {id: 3, label: HEAD, length: 0.07775859019839805, volume: 0.11593926081558592, height: 0.9017857142857142}
- {id: 4, label: LEG_A, length: 0.2615336396418472, volume: 0.24734982332155478, height: 0.2630090997437936}
- {id: 5, label: ARM_A, length: 0.16623231450848155, volume: 0.10514755037723236,
  height: 0.7699443413729128}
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
