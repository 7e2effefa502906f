id: syn-0550
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.15809729590150037, volume: 0.09297002724795642,
  height: 0.7114726027397261}
- {id: 1, label: LEG_B, length: 0.2449255406468076, volume: 0.24479564032697548, height: 0.4072338380197068}
- {id: 2, label: HEAD, length: 0.08631698334633361, volume: 0.12403269754768392, height: 0.9027397260273973}
- {id: 3, label: BODY, length: 0.08873121667702488, volume: 0.20185286103542235, height: 0.6722983257229832}
- {id: 4, label: ARM_A, length: 0.14759802741350833, volume: 0.10724795640326976,
  height: 0.7207347447073474}
- {id: 5, label: LEG_A, length: 0.274330936014825, volume: 0.2291008174386921, height: 0.25660115147905493}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
