id: syn-3959
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3540
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3540
nodes:
- {id: 0, label: LEG_B, length: 0.1836624093936896, volume: 0.07175925925925927, height: 0.12414800389483935}
- {id: 1, label: LEG_A, length: 0.12795043921611737, volume: 0.0613425925925926, height: 0.14556962025316458}
- {id: 2, label: UNLABELED, length: 0.022636335355556116, volume: 0.009516460905349794,
  height: 0.003164556962025319}
- {id: 3, label: ARM_B, length: 0.1507087773282459, volume: 0.11329732510288067, height: 0.6973532796317606}
- {id: 4, label: BODY_LEGS, length: 0.2421093541303155, volume: 0.49794238683127573,
  height: 0.5253164556962024}
- {id: 5, label: BODY, length: 0.02605219922936292, volume: 0.03433641975308642, height: 0.7837552742616033}
- {id: 6, label: HEAD, length: 0.09233232302393393, volume: 0.1364454732510288, height: 0.9047995780590717}
- {id: 7, label: ARM_A, length: 0.15454816232277857, volume: 0.07536008230452676,
  height: 0.6891062523973918}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [3, 4]
- [3, 5]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
