# bad (issue "Trust"): a symbolic planar arm of 400 links, beyond the limit of 100 moving
# joints (generate ran for minutes without progress). `--max-joints 400` would accept it.
name: planar400
convention: modified
gravity: [0, -g, 0]
parameters:
  g: symbolic
  m1: symbolic
  m2: symbolic
  m3: symbolic
  m4: symbolic
  m5: symbolic
  m6: symbolic
  m7: symbolic
  m8: symbolic
  m9: symbolic
  m10: symbolic
  m11: symbolic
  m12: symbolic
  m13: symbolic
  m14: symbolic
  m15: symbolic
  m16: symbolic
  m17: symbolic
  m18: symbolic
  m19: symbolic
  m20: symbolic
  m21: symbolic
  m22: symbolic
  m23: symbolic
  m24: symbolic
  m25: symbolic
  m26: symbolic
  m27: symbolic
  m28: symbolic
  m29: symbolic
  m30: symbolic
  m31: symbolic
  m32: symbolic
  m33: symbolic
  m34: symbolic
  m35: symbolic
  m36: symbolic
  m37: symbolic
  m38: symbolic
  m39: symbolic
  m40: symbolic
  m41: symbolic
  m42: symbolic
  m43: symbolic
  m44: symbolic
  m45: symbolic
  m46: symbolic
  m47: symbolic
  m48: symbolic
  m49: symbolic
  m50: symbolic
  m51: symbolic
  m52: symbolic
  m53: symbolic
  m54: symbolic
  m55: symbolic
  m56: symbolic
  m57: symbolic
  m58: symbolic
  m59: symbolic
  m60: symbolic
  m61: symbolic
  m62: symbolic
  m63: symbolic
  m64: symbolic
  m65: symbolic
  m66: symbolic
  m67: symbolic
  m68: symbolic
  m69: symbolic
  m70: symbolic
  m71: symbolic
  m72: symbolic
  m73: symbolic
  m74: symbolic
  m75: symbolic
  m76: symbolic
  m77: symbolic
  m78: symbolic
  m79: symbolic
  m80: symbolic
  m81: symbolic
  m82: symbolic
  m83: symbolic
  m84: symbolic
  m85: symbolic
  m86: symbolic
  m87: symbolic
  m88: symbolic
  m89: symbolic
  m90: symbolic
  m91: symbolic
  m92: symbolic
  m93: symbolic
  m94: symbolic
  m95: symbolic
  m96: symbolic
  m97: symbolic
  m98: symbolic
  m99: symbolic
  m100: symbolic
  m101: symbolic
  m102: symbolic
  m103: symbolic
  m104: symbolic
  m105: symbolic
  m106: symbolic
  m107: symbolic
  m108: symbolic
  m109: symbolic
  m110: symbolic
  m111: symbolic
  m112: symbolic
  m113: symbolic
  m114: symbolic
  m115: symbolic
  m116: symbolic
  m117: symbolic
  m118: symbolic
  m119: symbolic
  m120: symbolic
  m121: symbolic
  m122: symbolic
  m123: symbolic
  m124: symbolic
  m125: symbolic
  m126: symbolic
  m127: symbolic
  m128: symbolic
  m129: symbolic
  m130: symbolic
  m131: symbolic
  m132: symbolic
  m133: symbolic
  m134: symbolic
  m135: symbolic
  m136: symbolic
  m137: symbolic
  m138: symbolic
  m139: symbolic
  m140: symbolic
  m141: symbolic
  m142: symbolic
  m143: symbolic
  m144: symbolic
  m145: symbolic
  m146: symbolic
  m147: symbolic
  m148: symbolic
  m149: symbolic
  m150: symbolic
  m151: symbolic
  m152: symbolic
  m153: symbolic
  m154: symbolic
  m155: symbolic
  m156: symbolic
  m157: symbolic
  m158: symbolic
  m159: symbolic
  m160: symbolic
  m161: symbolic
  m162: symbolic
  m163: symbolic
  m164: symbolic
  m165: symbolic
  m166: symbolic
  m167: symbolic
  m168: symbolic
  m169: symbolic
  m170: symbolic
  m171: symbolic
  m172: symbolic
  m173: symbolic
  m174: symbolic
  m175: symbolic
  m176: symbolic
  m177: symbolic
  m178: symbolic
  m179: symbolic
  m180: symbolic
  m181: symbolic
  m182: symbolic
  m183: symbolic
  m184: symbolic
  m185: symbolic
  m186: symbolic
  m187: symbolic
  m188: symbolic
  m189: symbolic
  m190: symbolic
  m191: symbolic
  m192: symbolic
  m193: symbolic
  m194: symbolic
  m195: symbolic
  m196: symbolic
  m197: symbolic
  m198: symbolic
  m199: symbolic
  m200: symbolic
  m201: symbolic
  m202: symbolic
  m203: symbolic
  m204: symbolic
  m205: symbolic
  m206: symbolic
  m207: symbolic
  m208: symbolic
  m209: symbolic
  m210: symbolic
  m211: symbolic
  m212: symbolic
  m213: symbolic
  m214: symbolic
  m215: symbolic
  m216: symbolic
  m217: symbolic
  m218: symbolic
  m219: symbolic
  m220: symbolic
  m221: symbolic
  m222: symbolic
  m223: symbolic
  m224: symbolic
  m225: symbolic
  m226: symbolic
  m227: symbolic
  m228: symbolic
  m229: symbolic
  m230: symbolic
  m231: symbolic
  m232: symbolic
  m233: symbolic
  m234: symbolic
  m235: symbolic
  m236: symbolic
  m237: symbolic
  m238: symbolic
  m239: symbolic
  m240: symbolic
  m241: symbolic
  m242: symbolic
  m243: symbolic
  m244: symbolic
  m245: symbolic
  m246: symbolic
  m247: symbolic
  m248: symbolic
  m249: symbolic
  m250: symbolic
  m251: symbolic
  m252: symbolic
  m253: symbolic
  m254: symbolic
  m255: symbolic
  m256: symbolic
  m257: symbolic
  m258: symbolic
  m259: symbolic
  m260: symbolic
  m261: symbolic
  m262: symbolic
  m263: symbolic
  m264: symbolic
  m265: symbolic
  m266: symbolic
  m267: symbolic
  m268: symbolic
  m269: symbolic
  m270: symbolic
  m271: symbolic
  m272: symbolic
  m273: symbolic
  m274: symbolic
  m275: symbolic
  m276: symbolic
  m277: symbolic
  m278: symbolic
  m279: symbolic
  m280: symbolic
  m281: symbolic
  m282: symbolic
  m283: symbolic
  m284: symbolic
  m285: symbolic
  m286: symbolic
  m287: symbolic
  m288: symbolic
  m289: symbolic
  m290: symbolic
  m291: symbolic
  m292: symbolic
  m293: symbolic
  m294: symbolic
  m295: symbolic
  m296: symbolic
  m297: symbolic
  m298: symbolic
  m299: symbolic
  m300: symbolic
  m301: symbolic
  m302: symbolic
  m303: symbolic
  m304: symbolic
  m305: symbolic
  m306: symbolic
  m307: symbolic
  m308: symbolic
  m309: symbolic
  m310: symbolic
  m311: symbolic
  m312: symbolic
  m313: symbolic
  m314: symbolic
  m315: symbolic
  m316: symbolic
  m317: symbolic
  m318: symbolic
  m319: symbolic
  m320: symbolic
  m321: symbolic
  m322: symbolic
  m323: symbolic
  m324: symbolic
  m325: symbolic
  m326: symbolic
  m327: symbolic
  m328: symbolic
  m329: symbolic
  m330: symbolic
  m331: symbolic
  m332: symbolic
  m333: symbolic
  m334: symbolic
  m335: symbolic
  m336: symbolic
  m337: symbolic
  m338: symbolic
  m339: symbolic
  m340: symbolic
  m341: symbolic
  m342: symbolic
  m343: symbolic
  m344: symbolic
  m345: symbolic
  m346: symbolic
  m347: symbolic
  m348: symbolic
  m349: symbolic
  m350: symbolic
  m351: symbolic
  m352: symbolic
  m353: symbolic
  m354: symbolic
  m355: symbolic
  m356: symbolic
  m357: symbolic
  m358: symbolic
  m359: symbolic
  m360: symbolic
  m361: symbolic
  m362: symbolic
  m363: symbolic
  m364: symbolic
  m365: symbolic
  m366: symbolic
  m367: symbolic
  m368: symbolic
  m369: symbolic
  m370: symbolic
  m371: symbolic
  m372: symbolic
  m373: symbolic
  m374: symbolic
  m375: symbolic
  m376: symbolic
  m377: symbolic
  m378: symbolic
  m379: symbolic
  m380: symbolic
  m381: symbolic
  m382: symbolic
  m383: symbolic
  m384: symbolic
  m385: symbolic
  m386: symbolic
  m387: symbolic
  m388: symbolic
  m389: symbolic
  m390: symbolic
  m391: symbolic
  m392: symbolic
  m393: symbolic
  m394: symbolic
  m395: symbolic
  m396: symbolic
  m397: symbolic
  m398: symbolic
  m399: symbolic
  m400: symbolic
  a1: symbolic
  a2: symbolic
  a3: symbolic
  a4: symbolic
  a5: symbolic
  a6: symbolic
  a7: symbolic
  a8: symbolic
  a9: symbolic
  a10: symbolic
  a11: symbolic
  a12: symbolic
  a13: symbolic
  a14: symbolic
  a15: symbolic
  a16: symbolic
  a17: symbolic
  a18: symbolic
  a19: symbolic
  a20: symbolic
  a21: symbolic
  a22: symbolic
  a23: symbolic
  a24: symbolic
  a25: symbolic
  a26: symbolic
  a27: symbolic
  a28: symbolic
  a29: symbolic
  a30: symbolic
  a31: symbolic
  a32: symbolic
  a33: symbolic
  a34: symbolic
  a35: symbolic
  a36: symbolic
  a37: symbolic
  a38: symbolic
  a39: symbolic
  a40: symbolic
  a41: symbolic
  a42: symbolic
  a43: symbolic
  a44: symbolic
  a45: symbolic
  a46: symbolic
  a47: symbolic
  a48: symbolic
  a49: symbolic
  a50: symbolic
  a51: symbolic
  a52: symbolic
  a53: symbolic
  a54: symbolic
  a55: symbolic
  a56: symbolic
  a57: symbolic
  a58: symbolic
  a59: symbolic
  a60: symbolic
  a61: symbolic
  a62: symbolic
  a63: symbolic
  a64: symbolic
  a65: symbolic
  a66: symbolic
  a67: symbolic
  a68: symbolic
  a69: symbolic
  a70: symbolic
  a71: symbolic
  a72: symbolic
  a73: symbolic
  a74: symbolic
  a75: symbolic
  a76: symbolic
  a77: symbolic
  a78: symbolic
  a79: symbolic
  a80: symbolic
  a81: symbolic
  a82: symbolic
  a83: symbolic
  a84: symbolic
  a85: symbolic
  a86: symbolic
  a87: symbolic
  a88: symbolic
  a89: symbolic
  a90: symbolic
  a91: symbolic
  a92: symbolic
  a93: symbolic
  a94: symbolic
  a95: symbolic
  a96: symbolic
  a97: symbolic
  a98: symbolic
  a99: symbolic
  a100: symbolic
  a101: symbolic
  a102: symbolic
  a103: symbolic
  a104: symbolic
  a105: symbolic
  a106: symbolic
  a107: symbolic
  a108: symbolic
  a109: symbolic
  a110: symbolic
  a111: symbolic
  a112: symbolic
  a113: symbolic
  a114: symbolic
  a115: symbolic
  a116: symbolic
  a117: symbolic
  a118: symbolic
  a119: symbolic
  a120: symbolic
  a121: symbolic
  a122: symbolic
  a123: symbolic
  a124: symbolic
  a125: symbolic
  a126: symbolic
  a127: symbolic
  a128: symbolic
  a129: symbolic
  a130: symbolic
  a131: symbolic
  a132: symbolic
  a133: symbolic
  a134: symbolic
  a135: symbolic
  a136: symbolic
  a137: symbolic
  a138: symbolic
  a139: symbolic
  a140: symbolic
  a141: symbolic
  a142: symbolic
  a143: symbolic
  a144: symbolic
  a145: symbolic
  a146: symbolic
  a147: symbolic
  a148: symbolic
  a149: symbolic
  a150: symbolic
  a151: symbolic
  a152: symbolic
  a153: symbolic
  a154: symbolic
  a155: symbolic
  a156: symbolic
  a157: symbolic
  a158: symbolic
  a159: symbolic
  a160: symbolic
  a161: symbolic
  a162: symbolic
  a163: symbolic
  a164: symbolic
  a165: symbolic
  a166: symbolic
  a167: symbolic
  a168: symbolic
  a169: symbolic
  a170: symbolic
  a171: symbolic
  a172: symbolic
  a173: symbolic
  a174: symbolic
  a175: symbolic
  a176: symbolic
  a177: symbolic
  a178: symbolic
  a179: symbolic
  a180: symbolic
  a181: symbolic
  a182: symbolic
  a183: symbolic
  a184: symbolic
  a185: symbolic
  a186: symbolic
  a187: symbolic
  a188: symbolic
  a189: symbolic
  a190: symbolic
  a191: symbolic
  a192: symbolic
  a193: symbolic
  a194: symbolic
  a195: symbolic
  a196: symbolic
  a197: symbolic
  a198: symbolic
  a199: symbolic
  a200: symbolic
  a201: symbolic
  a202: symbolic
  a203: symbolic
  a204: symbolic
  a205: symbolic
  a206: symbolic
  a207: symbolic
  a208: symbolic
  a209: symbolic
  a210: symbolic
  a211: symbolic
  a212: symbolic
  a213: symbolic
  a214: symbolic
  a215: symbolic
  a216: symbolic
  a217: symbolic
  a218: symbolic
  a219: symbolic
  a220: symbolic
  a221: symbolic
  a222: symbolic
  a223: symbolic
  a224: symbolic
  a225: symbolic
  a226: symbolic
  a227: symbolic
  a228: symbolic
  a229: symbolic
  a230: symbolic
  a231: symbolic
  a232: symbolic
  a233: symbolic
  a234: symbolic
  a235: symbolic
  a236: symbolic
  a237: symbolic
  a238: symbolic
  a239: symbolic
  a240: symbolic
  a241: symbolic
  a242: symbolic
  a243: symbolic
  a244: symbolic
  a245: symbolic
  a246: symbolic
  a247: symbolic
  a248: symbolic
  a249: symbolic
  a250: symbolic
  a251: symbolic
  a252: symbolic
  a253: symbolic
  a254: symbolic
  a255: symbolic
  a256: symbolic
  a257: symbolic
  a258: symbolic
  a259: symbolic
  a260: symbolic
  a261: symbolic
  a262: symbolic
  a263: symbolic
  a264: symbolic
  a265: symbolic
  a266: symbolic
  a267: symbolic
  a268: symbolic
  a269: symbolic
  a270: symbolic
  a271: symbolic
  a272: symbolic
  a273: symbolic
  a274: symbolic
  a275: symbolic
  a276: symbolic
  a277: symbolic
  a278: symbolic
  a279: symbolic
  a280: symbolic
  a281: symbolic
  a282: symbolic
  a283: symbolic
  a284: symbolic
  a285: symbolic
  a286: symbolic
  a287: symbolic
  a288: symbolic
  a289: symbolic
  a290: symbolic
  a291: symbolic
  a292: symbolic
  a293: symbolic
  a294: symbolic
  a295: symbolic
  a296: symbolic
  a297: symbolic
  a298: symbolic
  a299: symbolic
  a300: symbolic
  a301: symbolic
  a302: symbolic
  a303: symbolic
  a304: symbolic
  a305: symbolic
  a306: symbolic
  a307: symbolic
  a308: symbolic
  a309: symbolic
  a310: symbolic
  a311: symbolic
  a312: symbolic
  a313: symbolic
  a314: symbolic
  a315: symbolic
  a316: symbolic
  a317: symbolic
  a318: symbolic
  a319: symbolic
  a320: symbolic
  a321: symbolic
  a322: symbolic
  a323: symbolic
  a324: symbolic
  a325: symbolic
  a326: symbolic
  a327: symbolic
  a328: symbolic
  a329: symbolic
  a330: symbolic
  a331: symbolic
  a332: symbolic
  a333: symbolic
  a334: symbolic
  a335: symbolic
  a336: symbolic
  a337: symbolic
  a338: symbolic
  a339: symbolic
  a340: symbolic
  a341: symbolic
  a342: symbolic
  a343: symbolic
  a344: symbolic
  a345: symbolic
  a346: symbolic
  a347: symbolic
  a348: symbolic
  a349: symbolic
  a350: symbolic
  a351: symbolic
  a352: symbolic
  a353: symbolic
  a354: symbolic
  a355: symbolic
  a356: symbolic
  a357: symbolic
  a358: symbolic
  a359: symbolic
  a360: symbolic
  a361: symbolic
  a362: symbolic
  a363: symbolic
  a364: symbolic
  a365: symbolic
  a366: symbolic
  a367: symbolic
  a368: symbolic
  a369: symbolic
  a370: symbolic
  a371: symbolic
  a372: symbolic
  a373: symbolic
  a374: symbolic
  a375: symbolic
  a376: symbolic
  a377: symbolic
  a378: symbolic
  a379: symbolic
  a380: symbolic
  a381: symbolic
  a382: symbolic
  a383: symbolic
  a384: symbolic
  a385: symbolic
  a386: symbolic
  a387: symbolic
  a388: symbolic
  a389: symbolic
  a390: symbolic
  a391: symbolic
  a392: symbolic
  a393: symbolic
  a394: symbolic
  a395: symbolic
  a396: symbolic
  a397: symbolic
  a398: symbolic
  a399: symbolic
  a400: symbolic
links:
  - {name: link1, joint: revolute, a: 0, mass: m1, com: [a1, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link2, joint: revolute, a: a1, mass: m2, com: [a2, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link3, joint: revolute, a: a2, mass: m3, com: [a3, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link4, joint: revolute, a: a3, mass: m4, com: [a4, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link5, joint: revolute, a: a4, mass: m5, com: [a5, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link6, joint: revolute, a: a5, mass: m6, com: [a6, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link7, joint: revolute, a: a6, mass: m7, com: [a7, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link8, joint: revolute, a: a7, mass: m8, com: [a8, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link9, joint: revolute, a: a8, mass: m9, com: [a9, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link10, joint: revolute, a: a9, mass: m10, com: [a10, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link11, joint: revolute, a: a10, mass: m11, com: [a11, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link12, joint: revolute, a: a11, mass: m12, com: [a12, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link13, joint: revolute, a: a12, mass: m13, com: [a13, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link14, joint: revolute, a: a13, mass: m14, com: [a14, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link15, joint: revolute, a: a14, mass: m15, com: [a15, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link16, joint: revolute, a: a15, mass: m16, com: [a16, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link17, joint: revolute, a: a16, mass: m17, com: [a17, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link18, joint: revolute, a: a17, mass: m18, com: [a18, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link19, joint: revolute, a: a18, mass: m19, com: [a19, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link20, joint: revolute, a: a19, mass: m20, com: [a20, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link21, joint: revolute, a: a20, mass: m21, com: [a21, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link22, joint: revolute, a: a21, mass: m22, com: [a22, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link23, joint: revolute, a: a22, mass: m23, com: [a23, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link24, joint: revolute, a: a23, mass: m24, com: [a24, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link25, joint: revolute, a: a24, mass: m25, com: [a25, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link26, joint: revolute, a: a25, mass: m26, com: [a26, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link27, joint: revolute, a: a26, mass: m27, com: [a27, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link28, joint: revolute, a: a27, mass: m28, com: [a28, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link29, joint: revolute, a: a28, mass: m29, com: [a29, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link30, joint: revolute, a: a29, mass: m30, com: [a30, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link31, joint: revolute, a: a30, mass: m31, com: [a31, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link32, joint: revolute, a: a31, mass: m32, com: [a32, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link33, joint: revolute, a: a32, mass: m33, com: [a33, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link34, joint: revolute, a: a33, mass: m34, com: [a34, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link35, joint: revolute, a: a34, mass: m35, com: [a35, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link36, joint: revolute, a: a35, mass: m36, com: [a36, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link37, joint: revolute, a: a36, mass: m37, com: [a37, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link38, joint: revolute, a: a37, mass: m38, com: [a38, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link39, joint: revolute, a: a38, mass: m39, com: [a39, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link40, joint: revolute, a: a39, mass: m40, com: [a40, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link41, joint: revolute, a: a40, mass: m41, com: [a41, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link42, joint: revolute, a: a41, mass: m42, com: [a42, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link43, joint: revolute, a: a42, mass: m43, com: [a43, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link44, joint: revolute, a: a43, mass: m44, com: [a44, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link45, joint: revolute, a: a44, mass: m45, com: [a45, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link46, joint: revolute, a: a45, mass: m46, com: [a46, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link47, joint: revolute, a: a46, mass: m47, com: [a47, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link48, joint: revolute, a: a47, mass: m48, com: [a48, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link49, joint: revolute, a: a48, mass: m49, com: [a49, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link50, joint: revolute, a: a49, mass: m50, com: [a50, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link51, joint: revolute, a: a50, mass: m51, com: [a51, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link52, joint: revolute, a: a51, mass: m52, com: [a52, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link53, joint: revolute, a: a52, mass: m53, com: [a53, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link54, joint: revolute, a: a53, mass: m54, com: [a54, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link55, joint: revolute, a: a54, mass: m55, com: [a55, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link56, joint: revolute, a: a55, mass: m56, com: [a56, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link57, joint: revolute, a: a56, mass: m57, com: [a57, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link58, joint: revolute, a: a57, mass: m58, com: [a58, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link59, joint: revolute, a: a58, mass: m59, com: [a59, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link60, joint: revolute, a: a59, mass: m60, com: [a60, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link61, joint: revolute, a: a60, mass: m61, com: [a61, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link62, joint: revolute, a: a61, mass: m62, com: [a62, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link63, joint: revolute, a: a62, mass: m63, com: [a63, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link64, joint: revolute, a: a63, mass: m64, com: [a64, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link65, joint: revolute, a: a64, mass: m65, com: [a65, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link66, joint: revolute, a: a65, mass: m66, com: [a66, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link67, joint: revolute, a: a66, mass: m67, com: [a67, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link68, joint: revolute, a: a67, mass: m68, com: [a68, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link69, joint: revolute, a: a68, mass: m69, com: [a69, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link70, joint: revolute, a: a69, mass: m70, com: [a70, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link71, joint: revolute, a: a70, mass: m71, com: [a71, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link72, joint: revolute, a: a71, mass: m72, com: [a72, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link73, joint: revolute, a: a72, mass: m73, com: [a73, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link74, joint: revolute, a: a73, mass: m74, com: [a74, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link75, joint: revolute, a: a74, mass: m75, com: [a75, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link76, joint: revolute, a: a75, mass: m76, com: [a76, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link77, joint: revolute, a: a76, mass: m77, com: [a77, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link78, joint: revolute, a: a77, mass: m78, com: [a78, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link79, joint: revolute, a: a78, mass: m79, com: [a79, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link80, joint: revolute, a: a79, mass: m80, com: [a80, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link81, joint: revolute, a: a80, mass: m81, com: [a81, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link82, joint: revolute, a: a81, mass: m82, com: [a82, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link83, joint: revolute, a: a82, mass: m83, com: [a83, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link84, joint: revolute, a: a83, mass: m84, com: [a84, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link85, joint: revolute, a: a84, mass: m85, com: [a85, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link86, joint: revolute, a: a85, mass: m86, com: [a86, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link87, joint: revolute, a: a86, mass: m87, com: [a87, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link88, joint: revolute, a: a87, mass: m88, com: [a88, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link89, joint: revolute, a: a88, mass: m89, com: [a89, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link90, joint: revolute, a: a89, mass: m90, com: [a90, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link91, joint: revolute, a: a90, mass: m91, com: [a91, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link92, joint: revolute, a: a91, mass: m92, com: [a92, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link93, joint: revolute, a: a92, mass: m93, com: [a93, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link94, joint: revolute, a: a93, mass: m94, com: [a94, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link95, joint: revolute, a: a94, mass: m95, com: [a95, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link96, joint: revolute, a: a95, mass: m96, com: [a96, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link97, joint: revolute, a: a96, mass: m97, com: [a97, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link98, joint: revolute, a: a97, mass: m98, com: [a98, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link99, joint: revolute, a: a98, mass: m99, com: [a99, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link100, joint: revolute, a: a99, mass: m100, com: [a100, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link101, joint: revolute, a: a100, mass: m101, com: [a101, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link102, joint: revolute, a: a101, mass: m102, com: [a102, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link103, joint: revolute, a: a102, mass: m103, com: [a103, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link104, joint: revolute, a: a103, mass: m104, com: [a104, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link105, joint: revolute, a: a104, mass: m105, com: [a105, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link106, joint: revolute, a: a105, mass: m106, com: [a106, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link107, joint: revolute, a: a106, mass: m107, com: [a107, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link108, joint: revolute, a: a107, mass: m108, com: [a108, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link109, joint: revolute, a: a108, mass: m109, com: [a109, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link110, joint: revolute, a: a109, mass: m110, com: [a110, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link111, joint: revolute, a: a110, mass: m111, com: [a111, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link112, joint: revolute, a: a111, mass: m112, com: [a112, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link113, joint: revolute, a: a112, mass: m113, com: [a113, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link114, joint: revolute, a: a113, mass: m114, com: [a114, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link115, joint: revolute, a: a114, mass: m115, com: [a115, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link116, joint: revolute, a: a115, mass: m116, com: [a116, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link117, joint: revolute, a: a116, mass: m117, com: [a117, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link118, joint: revolute, a: a117, mass: m118, com: [a118, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link119, joint: revolute, a: a118, mass: m119, com: [a119, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link120, joint: revolute, a: a119, mass: m120, com: [a120, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link121, joint: revolute, a: a120, mass: m121, com: [a121, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link122, joint: revolute, a: a121, mass: m122, com: [a122, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link123, joint: revolute, a: a122, mass: m123, com: [a123, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link124, joint: revolute, a: a123, mass: m124, com: [a124, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link125, joint: revolute, a: a124, mass: m125, com: [a125, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link126, joint: revolute, a: a125, mass: m126, com: [a126, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link127, joint: revolute, a: a126, mass: m127, com: [a127, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link128, joint: revolute, a: a127, mass: m128, com: [a128, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link129, joint: revolute, a: a128, mass: m129, com: [a129, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link130, joint: revolute, a: a129, mass: m130, com: [a130, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link131, joint: revolute, a: a130, mass: m131, com: [a131, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link132, joint: revolute, a: a131, mass: m132, com: [a132, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link133, joint: revolute, a: a132, mass: m133, com: [a133, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link134, joint: revolute, a: a133, mass: m134, com: [a134, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link135, joint: revolute, a: a134, mass: m135, com: [a135, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link136, joint: revolute, a: a135, mass: m136, com: [a136, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link137, joint: revolute, a: a136, mass: m137, com: [a137, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link138, joint: revolute, a: a137, mass: m138, com: [a138, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link139, joint: revolute, a: a138, mass: m139, com: [a139, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link140, joint: revolute, a: a139, mass: m140, com: [a140, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link141, joint: revolute, a: a140, mass: m141, com: [a141, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link142, joint: revolute, a: a141, mass: m142, com: [a142, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link143, joint: revolute, a: a142, mass: m143, com: [a143, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link144, joint: revolute, a: a143, mass: m144, com: [a144, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link145, joint: revolute, a: a144, mass: m145, com: [a145, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link146, joint: revolute, a: a145, mass: m146, com: [a146, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link147, joint: revolute, a: a146, mass: m147, com: [a147, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link148, joint: revolute, a: a147, mass: m148, com: [a148, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link149, joint: revolute, a: a148, mass: m149, com: [a149, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link150, joint: revolute, a: a149, mass: m150, com: [a150, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link151, joint: revolute, a: a150, mass: m151, com: [a151, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link152, joint: revolute, a: a151, mass: m152, com: [a152, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link153, joint: revolute, a: a152, mass: m153, com: [a153, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link154, joint: revolute, a: a153, mass: m154, com: [a154, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link155, joint: revolute, a: a154, mass: m155, com: [a155, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link156, joint: revolute, a: a155, mass: m156, com: [a156, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link157, joint: revolute, a: a156, mass: m157, com: [a157, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link158, joint: revolute, a: a157, mass: m158, com: [a158, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link159, joint: revolute, a: a158, mass: m159, com: [a159, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link160, joint: revolute, a: a159, mass: m160, com: [a160, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link161, joint: revolute, a: a160, mass: m161, com: [a161, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link162, joint: revolute, a: a161, mass: m162, com: [a162, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link163, joint: revolute, a: a162, mass: m163, com: [a163, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link164, joint: revolute, a: a163, mass: m164, com: [a164, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link165, joint: revolute, a: a164, mass: m165, com: [a165, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link166, joint: revolute, a: a165, mass: m166, com: [a166, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link167, joint: revolute, a: a166, mass: m167, com: [a167, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link168, joint: revolute, a: a167, mass: m168, com: [a168, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link169, joint: revolute, a: a168, mass: m169, com: [a169, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link170, joint: revolute, a: a169, mass: m170, com: [a170, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link171, joint: revolute, a: a170, mass: m171, com: [a171, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link172, joint: revolute, a: a171, mass: m172, com: [a172, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link173, joint: revolute, a: a172, mass: m173, com: [a173, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link174, joint: revolute, a: a173, mass: m174, com: [a174, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link175, joint: revolute, a: a174, mass: m175, com: [a175, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link176, joint: revolute, a: a175, mass: m176, com: [a176, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link177, joint: revolute, a: a176, mass: m177, com: [a177, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link178, joint: revolute, a: a177, mass: m178, com: [a178, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link179, joint: revolute, a: a178, mass: m179, com: [a179, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link180, joint: revolute, a: a179, mass: m180, com: [a180, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link181, joint: revolute, a: a180, mass: m181, com: [a181, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link182, joint: revolute, a: a181, mass: m182, com: [a182, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link183, joint: revolute, a: a182, mass: m183, com: [a183, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link184, joint: revolute, a: a183, mass: m184, com: [a184, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link185, joint: revolute, a: a184, mass: m185, com: [a185, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link186, joint: revolute, a: a185, mass: m186, com: [a186, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link187, joint: revolute, a: a186, mass: m187, com: [a187, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link188, joint: revolute, a: a187, mass: m188, com: [a188, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link189, joint: revolute, a: a188, mass: m189, com: [a189, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link190, joint: revolute, a: a189, mass: m190, com: [a190, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link191, joint: revolute, a: a190, mass: m191, com: [a191, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link192, joint: revolute, a: a191, mass: m192, com: [a192, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link193, joint: revolute, a: a192, mass: m193, com: [a193, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link194, joint: revolute, a: a193, mass: m194, com: [a194, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link195, joint: revolute, a: a194, mass: m195, com: [a195, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link196, joint: revolute, a: a195, mass: m196, com: [a196, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link197, joint: revolute, a: a196, mass: m197, com: [a197, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link198, joint: revolute, a: a197, mass: m198, com: [a198, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link199, joint: revolute, a: a198, mass: m199, com: [a199, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link200, joint: revolute, a: a199, mass: m200, com: [a200, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link201, joint: revolute, a: a200, mass: m201, com: [a201, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link202, joint: revolute, a: a201, mass: m202, com: [a202, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link203, joint: revolute, a: a202, mass: m203, com: [a203, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link204, joint: revolute, a: a203, mass: m204, com: [a204, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link205, joint: revolute, a: a204, mass: m205, com: [a205, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link206, joint: revolute, a: a205, mass: m206, com: [a206, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link207, joint: revolute, a: a206, mass: m207, com: [a207, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link208, joint: revolute, a: a207, mass: m208, com: [a208, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link209, joint: revolute, a: a208, mass: m209, com: [a209, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link210, joint: revolute, a: a209, mass: m210, com: [a210, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link211, joint: revolute, a: a210, mass: m211, com: [a211, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link212, joint: revolute, a: a211, mass: m212, com: [a212, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link213, joint: revolute, a: a212, mass: m213, com: [a213, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link214, joint: revolute, a: a213, mass: m214, com: [a214, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link215, joint: revolute, a: a214, mass: m215, com: [a215, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link216, joint: revolute, a: a215, mass: m216, com: [a216, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link217, joint: revolute, a: a216, mass: m217, com: [a217, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link218, joint: revolute, a: a217, mass: m218, com: [a218, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link219, joint: revolute, a: a218, mass: m219, com: [a219, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link220, joint: revolute, a: a219, mass: m220, com: [a220, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link221, joint: revolute, a: a220, mass: m221, com: [a221, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link222, joint: revolute, a: a221, mass: m222, com: [a222, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link223, joint: revolute, a: a222, mass: m223, com: [a223, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link224, joint: revolute, a: a223, mass: m224, com: [a224, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link225, joint: revolute, a: a224, mass: m225, com: [a225, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link226, joint: revolute, a: a225, mass: m226, com: [a226, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link227, joint: revolute, a: a226, mass: m227, com: [a227, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link228, joint: revolute, a: a227, mass: m228, com: [a228, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link229, joint: revolute, a: a228, mass: m229, com: [a229, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link230, joint: revolute, a: a229, mass: m230, com: [a230, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link231, joint: revolute, a: a230, mass: m231, com: [a231, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link232, joint: revolute, a: a231, mass: m232, com: [a232, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link233, joint: revolute, a: a232, mass: m233, com: [a233, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link234, joint: revolute, a: a233, mass: m234, com: [a234, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link235, joint: revolute, a: a234, mass: m235, com: [a235, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link236, joint: revolute, a: a235, mass: m236, com: [a236, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link237, joint: revolute, a: a236, mass: m237, com: [a237, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link238, joint: revolute, a: a237, mass: m238, com: [a238, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link239, joint: revolute, a: a238, mass: m239, com: [a239, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link240, joint: revolute, a: a239, mass: m240, com: [a240, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link241, joint: revolute, a: a240, mass: m241, com: [a241, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link242, joint: revolute, a: a241, mass: m242, com: [a242, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link243, joint: revolute, a: a242, mass: m243, com: [a243, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link244, joint: revolute, a: a243, mass: m244, com: [a244, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link245, joint: revolute, a: a244, mass: m245, com: [a245, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link246, joint: revolute, a: a245, mass: m246, com: [a246, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link247, joint: revolute, a: a246, mass: m247, com: [a247, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link248, joint: revolute, a: a247, mass: m248, com: [a248, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link249, joint: revolute, a: a248, mass: m249, com: [a249, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link250, joint: revolute, a: a249, mass: m250, com: [a250, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link251, joint: revolute, a: a250, mass: m251, com: [a251, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link252, joint: revolute, a: a251, mass: m252, com: [a252, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link253, joint: revolute, a: a252, mass: m253, com: [a253, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link254, joint: revolute, a: a253, mass: m254, com: [a254, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link255, joint: revolute, a: a254, mass: m255, com: [a255, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link256, joint: revolute, a: a255, mass: m256, com: [a256, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link257, joint: revolute, a: a256, mass: m257, com: [a257, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link258, joint: revolute, a: a257, mass: m258, com: [a258, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link259, joint: revolute, a: a258, mass: m259, com: [a259, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link260, joint: revolute, a: a259, mass: m260, com: [a260, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link261, joint: revolute, a: a260, mass: m261, com: [a261, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link262, joint: revolute, a: a261, mass: m262, com: [a262, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link263, joint: revolute, a: a262, mass: m263, com: [a263, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link264, joint: revolute, a: a263, mass: m264, com: [a264, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link265, joint: revolute, a: a264, mass: m265, com: [a265, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link266, joint: revolute, a: a265, mass: m266, com: [a266, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link267, joint: revolute, a: a266, mass: m267, com: [a267, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link268, joint: revolute, a: a267, mass: m268, com: [a268, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link269, joint: revolute, a: a268, mass: m269, com: [a269, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link270, joint: revolute, a: a269, mass: m270, com: [a270, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link271, joint: revolute, a: a270, mass: m271, com: [a271, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link272, joint: revolute, a: a271, mass: m272, com: [a272, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link273, joint: revolute, a: a272, mass: m273, com: [a273, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link274, joint: revolute, a: a273, mass: m274, com: [a274, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link275, joint: revolute, a: a274, mass: m275, com: [a275, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link276, joint: revolute, a: a275, mass: m276, com: [a276, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link277, joint: revolute, a: a276, mass: m277, com: [a277, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link278, joint: revolute, a: a277, mass: m278, com: [a278, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link279, joint: revolute, a: a278, mass: m279, com: [a279, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link280, joint: revolute, a: a279, mass: m280, com: [a280, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link281, joint: revolute, a: a280, mass: m281, com: [a281, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link282, joint: revolute, a: a281, mass: m282, com: [a282, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link283, joint: revolute, a: a282, mass: m283, com: [a283, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link284, joint: revolute, a: a283, mass: m284, com: [a284, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link285, joint: revolute, a: a284, mass: m285, com: [a285, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link286, joint: revolute, a: a285, mass: m286, com: [a286, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link287, joint: revolute, a: a286, mass: m287, com: [a287, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link288, joint: revolute, a: a287, mass: m288, com: [a288, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link289, joint: revolute, a: a288, mass: m289, com: [a289, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link290, joint: revolute, a: a289, mass: m290, com: [a290, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link291, joint: revolute, a: a290, mass: m291, com: [a291, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link292, joint: revolute, a: a291, mass: m292, com: [a292, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link293, joint: revolute, a: a292, mass: m293, com: [a293, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link294, joint: revolute, a: a293, mass: m294, com: [a294, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link295, joint: revolute, a: a294, mass: m295, com: [a295, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link296, joint: revolute, a: a295, mass: m296, com: [a296, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link297, joint: revolute, a: a296, mass: m297, com: [a297, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link298, joint: revolute, a: a297, mass: m298, com: [a298, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link299, joint: revolute, a: a298, mass: m299, com: [a299, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link300, joint: revolute, a: a299, mass: m300, com: [a300, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link301, joint: revolute, a: a300, mass: m301, com: [a301, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link302, joint: revolute, a: a301, mass: m302, com: [a302, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link303, joint: revolute, a: a302, mass: m303, com: [a303, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link304, joint: revolute, a: a303, mass: m304, com: [a304, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link305, joint: revolute, a: a304, mass: m305, com: [a305, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link306, joint: revolute, a: a305, mass: m306, com: [a306, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link307, joint: revolute, a: a306, mass: m307, com: [a307, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link308, joint: revolute, a: a307, mass: m308, com: [a308, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link309, joint: revolute, a: a308, mass: m309, com: [a309, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link310, joint: revolute, a: a309, mass: m310, com: [a310, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link311, joint: revolute, a: a310, mass: m311, com: [a311, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link312, joint: revolute, a: a311, mass: m312, com: [a312, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link313, joint: revolute, a: a312, mass: m313, com: [a313, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link314, joint: revolute, a: a313, mass: m314, com: [a314, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link315, joint: revolute, a: a314, mass: m315, com: [a315, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link316, joint: revolute, a: a315, mass: m316, com: [a316, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link317, joint: revolute, a: a316, mass: m317, com: [a317, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link318, joint: revolute, a: a317, mass: m318, com: [a318, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link319, joint: revolute, a: a318, mass: m319, com: [a319, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link320, joint: revolute, a: a319, mass: m320, com: [a320, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link321, joint: revolute, a: a320, mass: m321, com: [a321, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link322, joint: revolute, a: a321, mass: m322, com: [a322, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link323, joint: revolute, a: a322, mass: m323, com: [a323, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link324, joint: revolute, a: a323, mass: m324, com: [a324, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link325, joint: revolute, a: a324, mass: m325, com: [a325, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link326, joint: revolute, a: a325, mass: m326, com: [a326, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link327, joint: revolute, a: a326, mass: m327, com: [a327, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link328, joint: revolute, a: a327, mass: m328, com: [a328, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link329, joint: revolute, a: a328, mass: m329, com: [a329, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link330, joint: revolute, a: a329, mass: m330, com: [a330, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link331, joint: revolute, a: a330, mass: m331, com: [a331, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link332, joint: revolute, a: a331, mass: m332, com: [a332, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link333, joint: revolute, a: a332, mass: m333, com: [a333, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link334, joint: revolute, a: a333, mass: m334, com: [a334, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link335, joint: revolute, a: a334, mass: m335, com: [a335, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link336, joint: revolute, a: a335, mass: m336, com: [a336, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link337, joint: revolute, a: a336, mass: m337, com: [a337, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link338, joint: revolute, a: a337, mass: m338, com: [a338, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link339, joint: revolute, a: a338, mass: m339, com: [a339, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link340, joint: revolute, a: a339, mass: m340, com: [a340, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link341, joint: revolute, a: a340, mass: m341, com: [a341, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link342, joint: revolute, a: a341, mass: m342, com: [a342, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link343, joint: revolute, a: a342, mass: m343, com: [a343, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link344, joint: revolute, a: a343, mass: m344, com: [a344, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link345, joint: revolute, a: a344, mass: m345, com: [a345, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link346, joint: revolute, a: a345, mass: m346, com: [a346, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link347, joint: revolute, a: a346, mass: m347, com: [a347, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link348, joint: revolute, a: a347, mass: m348, com: [a348, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link349, joint: revolute, a: a348, mass: m349, com: [a349, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link350, joint: revolute, a: a349, mass: m350, com: [a350, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link351, joint: revolute, a: a350, mass: m351, com: [a351, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link352, joint: revolute, a: a351, mass: m352, com: [a352, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link353, joint: revolute, a: a352, mass: m353, com: [a353, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link354, joint: revolute, a: a353, mass: m354, com: [a354, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link355, joint: revolute, a: a354, mass: m355, com: [a355, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link356, joint: revolute, a: a355, mass: m356, com: [a356, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link357, joint: revolute, a: a356, mass: m357, com: [a357, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link358, joint: revolute, a: a357, mass: m358, com: [a358, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link359, joint: revolute, a: a358, mass: m359, com: [a359, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link360, joint: revolute, a: a359, mass: m360, com: [a360, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link361, joint: revolute, a: a360, mass: m361, com: [a361, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link362, joint: revolute, a: a361, mass: m362, com: [a362, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link363, joint: revolute, a: a362, mass: m363, com: [a363, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link364, joint: revolute, a: a363, mass: m364, com: [a364, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link365, joint: revolute, a: a364, mass: m365, com: [a365, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link366, joint: revolute, a: a365, mass: m366, com: [a366, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link367, joint: revolute, a: a366, mass: m367, com: [a367, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link368, joint: revolute, a: a367, mass: m368, com: [a368, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link369, joint: revolute, a: a368, mass: m369, com: [a369, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link370, joint: revolute, a: a369, mass: m370, com: [a370, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link371, joint: revolute, a: a370, mass: m371, com: [a371, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link372, joint: revolute, a: a371, mass: m372, com: [a372, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link373, joint: revolute, a: a372, mass: m373, com: [a373, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link374, joint: revolute, a: a373, mass: m374, com: [a374, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link375, joint: revolute, a: a374, mass: m375, com: [a375, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link376, joint: revolute, a: a375, mass: m376, com: [a376, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link377, joint: revolute, a: a376, mass: m377, com: [a377, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link378, joint: revolute, a: a377, mass: m378, com: [a378, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link379, joint: revolute, a: a378, mass: m379, com: [a379, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link380, joint: revolute, a: a379, mass: m380, com: [a380, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link381, joint: revolute, a: a380, mass: m381, com: [a381, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link382, joint: revolute, a: a381, mass: m382, com: [a382, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link383, joint: revolute, a: a382, mass: m383, com: [a383, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link384, joint: revolute, a: a383, mass: m384, com: [a384, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link385, joint: revolute, a: a384, mass: m385, com: [a385, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link386, joint: revolute, a: a385, mass: m386, com: [a386, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link387, joint: revolute, a: a386, mass: m387, com: [a387, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link388, joint: revolute, a: a387, mass: m388, com: [a388, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link389, joint: revolute, a: a388, mass: m389, com: [a389, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link390, joint: revolute, a: a389, mass: m390, com: [a390, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link391, joint: revolute, a: a390, mass: m391, com: [a391, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link392, joint: revolute, a: a391, mass: m392, com: [a392, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link393, joint: revolute, a: a392, mass: m393, com: [a393, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link394, joint: revolute, a: a393, mass: m394, com: [a394, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link395, joint: revolute, a: a394, mass: m395, com: [a395, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link396, joint: revolute, a: a395, mass: m396, com: [a396, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link397, joint: revolute, a: a396, mass: m397, com: [a397, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link398, joint: revolute, a: a397, mass: m398, com: [a398, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link399, joint: revolute, a: a398, mass: m399, com: [a399, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
  - {name: link400, joint: revolute, a: a399, mass: m400, com: [a400, 0, 0], inertia: {ixx: 0, iyy: 0, izz: 0}}
