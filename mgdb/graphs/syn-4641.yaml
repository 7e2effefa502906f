id: syn-4641
topology: ARM+BODY+BODY_ARM+BODY_LEGS+HEAD_UPARM+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:465
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 465
nodes:
- {id: 0, label: ARM_A, length: 0.08409571998618774, volume: 0.07413817972017886,
  height: 0.7256097560975612}
- {id: 1, label: BODY_LEGS, length: 0.09456567291836063, volume: 0.1828934083369393,
  height: 0.6400180668473352}
- {id: 2, label: BODY, length: 0.02013299764511501, volume: 0.018029712966969567,
  height: 0.7621951219512195}
- {id: 3, label: LEG_B, length: 0.134584845636142, volume: 0.14084811769796626, height: 0.35365853658536595}
- {id: 4, label: HEAD_UPARM, length: 0.09001025409893997, volume: 0.1526756094042983,
  height: 0.8902439024390244}
- {id: 5, label: LEG_A, length: 0.09689924665692057, volume: 0.04096350786095486,
  height: 0.1024818142918271}
- {id: 6, label: BODY_ARM, length: 0.1833050734335197, volume: 0.20020193278523005,
  height: 0.6844687412391365}
- {id: 7, label: LEG_A, length: 0.04113755201796918, volume: 0.01247656137314294,
  height: 0.24932249322493227}
- {id: 8, label: LEG_B, length: 0.016378018557206504, volume: 0.015649790855329585,
  height: 0.5121951219512196}
- {id: 9, label: LEG_B, length: 0.08922380042150242, volume: 0.10630318765325257,
  height: 0.38437217705510385}
- {id: 10, label: LEG_A, length: 0.14966681862813608, volume: 0.05581999134573778,
  height: 0.14487804878048782}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 6]
- [1, 8]
- [2, 4]
- [2, 6]
- [3, 5]
- [3, 7]
- [3, 8]
- [3, 9]
- [4, 6]
- [5, 7]
- [6, 8]
- [7, 9]
- [7, 10]
- [8, 9]
- [9, 10]
