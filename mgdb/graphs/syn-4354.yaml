id: syn-4354
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:240
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 240
nodes:
- {id: 0, label: ARM_B, length: 0.17215287087448636, volume: 0.08483896307934015,
  height: 0.891215106732348}
- {id: 1, label: HEAD, length: 0.06888049328469087, volume: 0.10853626603822991, height: 0.851190476190476}
- {id: 2, label: BODY, length: 0.014801171223506562, volume: 0.011914113642314744,
  height: 0.761904761904762}
- {id: 3, label: BODY_LEGS, length: 0.14319311762095696, volume: 0.38216810683424984,
  height: 0.5949441504997062}
- {id: 4, label: LEG_B, length: 0.20609347003670797, volume: 0.1569782665619272, height: 0.20875104427736008}
- {id: 5, label: ARM_A, length: 0.18933428664903007, volume: 0.09478921183555905,
  height: 0.8392857142857144}
- {id: 6, label: LEG_A, length: 0.20554459031062125, volume: 0.16077507200837915,
  height: 0.2096908939014202}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
