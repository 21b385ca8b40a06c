// The UI's words in English and Hungarian (the course's language; the
// Hungarian terms are the lab sheet's, for the terms of docs/lab-maths.md).
// One list below gives each string's id and both texts, so
// no id can lack a translation; tr() picks the current language. Pure C++:
// the font that can show the Hungarian letters is in ui/ui_font.hpp.
#pragma once

#include "scene/language.hpp"

#include "lighting/lighting.hpp"
#include "scene/scene.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace lightlab {

// X(id, English, Hungarian), UTF-8.
#define LIGHTLAB_STRINGS(X)                                                                                     \
    /* --- panels and sections --- */                                                                           \
    X(AppTitle, "LightLab", "LightLab – fénylabor")                                                              \
    X(PanelLab, "Lab", "Labor")                                                                                  \
    X(PanelScene, "Scene", "Színtér")                                                                            \
    X(PanelObjects, "Objects", "Objektumok")                                                                     \
    X(PanelLights, "Lights", "Fényforrások")                                                                     \
    X(PanelMaterial, "Material properties", "Anyagjellemzők")                                                    \
    X(PanelCamera, "Camera", "Kamera")                                                                           \
    X(PanelView, "View", "Nézet")                                                                                \
    X(PanelComparison, "Comparison", "Összehasonlítás")                                                          \
    X(PanelPitfalls, "Classic mistakes", "Klasszikus hibák")                                                     \
    X(PanelProbe, "Pixel probe", "Pixelszonda")                                                                  \
    X(PanelOverlays, "Overlays", "Segédrajzok")                                                                  \
    X(PanelShaders, "Shaders", "Árnyalók")                                                                       \
    X(PanelSettings, "Settings", "Beállítások")                                                                  \
    X(PanelMessages, "Messages", "Üzenetek")                                                                     \
    /* --- light model: shading modes, terms, specular models --- */                                           \
    X(LightModel, "Light model", "Fénymodell")                                                                   \
    X(Shading, "Shading", "Árnyalás")                                                                            \
    X(ShadingFlat, "Flat", "Konstans (flat)")                                                                    \
    X(ShadingGouraud, "Gouraud", "Gouraud-árnyalás")                                                             \
    X(ShadingPhong, "Phong", "Phong-árnyalás")                                                                   \
    X(Terms, "Terms", "Tagok")                                                                                   \
    X(TermsA, "Ambient", "Ambiens")                                                                              \
    X(TermsAD, "Ambient + diffuse", "Ambiens + diffúz")                                                          \
    X(TermsADS, "Ambient + diffuse + specular", "Ambiens + diffúz + spekuláris")                                 \
    X(SpecularModel, "Specular model", "Spekuláris modell")                                                      \
    X(SpecularPhong, "Phong (mirror direction r)", "Phong (r tükörirány)")                                       \
    X(SpecularBlinn, "Blinn (half vector h)", "Blinn (h felezővektor)")                                          \
    X(SceneAmbient, "Ambient light (La)", "Ambiens fény (La)")                                                   \
    X(Background, "Background", "Háttér")                                                                        \
    /* --- lights --- */                                                                                        \
    X(Light, "Light", "Fényforrás")                                                                              \
    X(PointLight, "Point light", "Pont fényforrás")                                                              \
    X(DirectionalLight, "Directional light", "Irány fényforrás")                                                 \
    X(AddPointLight, "Add point light", "Pont fényforrás hozzáadása")                                            \
    X(AddDirectionalLight, "Add directional light", "Irány fényforrás hozzáadása")                               \
    X(RemoveLight, "Remove light", "Fényforrás törlése")                                                         \
    X(LightOn, "On", "Bekapcsolva")                                                                              \
    X(LightPosition, "Position", "Pozíció")                                                                      \
    X(LightDirection, "Direction (the way the light travels)", "Irány (amerre a fény halad)")                    \
    X(LightDiffuse, "Diffuse light (Ld)", "Diffúz fény (Ld)")                                                    \
    X(LightSpecular, "Specular light (Ls)", "Spekuláris fény (Ls)")                                              \
    X(LightIntensity, "Light intensity", "Fényintenzitás")                                                       \
    X(Attenuation, "Attenuation (constant, linear, quadratic)", "Gyengülés (konstans, lineáris, négyzetes)")     \
    X(LightAnimate, "Move on a circle", "Körpályán mozog")                                                       \
    X(LightAnimateRadius, "Circle radius", "Kör sugara")                                                         \
    X(LightAnimateSpeed, "Speed", "Sebesség")                                                                    \
    /* --- objects --- */                                                                                       \
    X(Object, "Object", "Objektum")                                                                              \
    X(ObjectName, "Name", "Név")                                                                                 \
    X(AddObject, "Add object", "Objektum hozzáadása")                                                            \
    X(RemoveObject, "Remove object", "Objektum törlése")                                                         \
    X(ShapePlane, "Plane", "Sík")                                                                                \
    X(ShapeSphere, "Sphere", "Gömb")                                                                             \
    X(ShapeTorus, "Torus", "Tórusz")                                                                             \
    X(ShapeCube, "Cube", "Kocka")                                                                                \
    X(ShapeTeapot, "Teapot", "Teáskanna")                                                                        \
    X(ShapeMesh, "Model file", "Modellfájl")                                                                     \
    X(ModelPath, "Model file path", "Modellfájl elérési útja")                                                   \
    X(Transform, "Transform", "Transzformáció")                                                                  \
    X(Translate, "Translate", "Eltolás")                                                                         \
    X(RotateAxis, "Rotation axis", "Forgatási tengely")                                                          \
    X(RotateDegrees, "Rotation (degrees)", "Forgatás (fok)")                                                     \
    X(Scale, "Scale", "Skálázás")                                                                                \
    X(WorldMatrix, "World matrix", "Világ-mátrix")                                                               \
    X(InverseTranspose, "Inverse transpose", "Inverz transzponált")                                              \
    X(Tessellation, "Tessellation", "Tesszelláció")                                                              \
    X(Slices, "Slices", "Szeletek")                                                                              \
    X(Stacks, "Stacks", "Rétegek")                                                                               \
    X(Subdivisions, "Subdivisions", "Felosztás")                                                                 \
    X(Size, "Size", "Méret")                                                                                     \
    X(Radius, "Radius", "Sugár")                                                                                 \
    X(MajorRadius, "Ring radius", "Gyűrű sugara")                                                                \
    X(MinorRadius, "Tube radius", "Cső sugara")                                                                  \
    /* --- material --- */                                                                                      \
    X(Material, "Material", "Anyag")                                                                             \
    X(MaterialAmbient, "Ambient (Ka)", "Ambiens (Ka)")                                                           \
    X(MaterialDiffuse, "Diffuse (Kd)", "Diffúz (Kd)")                                                            \
    X(MaterialSpecular, "Specular (Ks)", "Spekuláris (Ks)")                                                      \
    X(Shininess, "Shininess (specular power)", "Fényesség (spekuláris hatvány)")                                 \
    X(Texture, "Texture", "Textúra")                                                                             \
    X(TextureOn, "Use the texture", "Textúra használata")                                                        \
    X(TexturePath, "Texture file", "Textúrafájl")                                                                \
    /* --- camera and views --- */                                                                              \
    X(Camera, "Camera", "Kamera")                                                                                \
    X(CameraOrbit, "Orbit camera", "Keringő kamera")                                                             \
    X(CameraFly, "Fly camera", "Repülő kamera")                                                                  \
    X(CameraAutoOrbit, "Auto-orbit", "Automatikus körözés")                                                      \
    X(CameraReset, "Reset camera (Home)", "Kamera alaphelyzetbe (Home)")                                         \
    X(CameraFrame, "Frame selection (F)", "Kijelölés a képbe (F)")                                               \
    X(FieldOfView, "Field of view (degrees)", "Látószög (fok)")                                                  \
    X(View, "View", "Nézet")                                                                                     \
    X(ViewSingle, "Single view", "Egy nézet")                                                                    \
    X(ViewGrid, "3x3 comparison grid (G)", "3x3-as összehasonlító rács (G)")                                     \
    X(ViewRow, "Flat / Gouraud / Phong row", "Konstans / Gouraud / Phong sor")                                   \
    /* --- pitfalls --- */                                                                                      \
    X(PitfallNormalWithWorld, "Normals by the world matrix, not its inverse transpose",                          \
      "Normálvektor a világ-mátrixszal, nem az inverz transzponálttal")                                          \
    X(PitfallNormalW1, "Normal's homogeneous coordinate left at 1",                                              \
      "A normálvektor homogén koordinátája 1 maradt")                                                            \
    X(PitfallNoRenormalize, "Interpolated normals not re-normalized",                                            \
      "Az interpolált normálvektor nincs újranormálva")                                                          \
    X(PitfallSpecularWithoutGate, "Specular without the di > 0 gate", "Spekuláris a di > 0 feltétel nélkül")     \
    /* the same, short, for the pitfall split's label */                                                       \
    X(PitfallShortNormalWithWorld, "normals by world", "normál a világ-mátrixszal")                             \
    X(PitfallShortNormalW1, "normal w = 1", "normál w = 1")                                                      \
    X(PitfallShortNoRenormalize, "not re-normalized", "nincs újranormálva")                                      \
    X(PitfallShortSpecularWithoutGate, "specular without gate", "spekuláris feltétel nélkül")                    \
    X(PitfallNoneOn, "none switched on", "egyik sincs bekapcsolva")                                              \
    /* the pitfall split on a scene that cannot show a mistake (app/pitfall_visibility.hpp) */                 \
    X(PitfallNotShown, "This scene does not show it:", "Ez a jelenet nem mutatja:")                             \
    X(PitfallNeedsNormalWithWorld, "normals by world differ only under a non-uniform scale",                     \
      "a világ-mátrixszal szorzott normál csak nem egyenletes skálázásnál tér el")                               \
    X(PitfallNeedsNormalW1,                                                                                     \
      "w = 1 changes nothing with the true inverse transpose (its translation is in the bottom row): it shows "  \
      "together with normals by world",                                                                          \
      "w = 1 az igazi inverz transzponálttal nem változtat semmin (az eltolás az alsó sorában van): a "          \
      "világ-mátrixszal szorzott normállal együtt látszik")                                                      \
    X(PitfallNeedsNoRenormalize, "the missing re-normalize shows with Phong shading on a coarse mesh",           \
      "az újranormálás hiánya durva hálón, Phong-árnyalással látszik")                                           \
    X(PitfallNeedsSpecularGate, "the missing gate shows where a light grazes a surface from behind",             \
      "a hiányzó feltétel ott látszik, ahol a fény hátulról súrolja a felületet")                               \
    X(ShowDemonstration, "Show a demonstration", "Mutasd egy példán")                                           \
    X(SceneFile, "Scene:", "Jelenet:")                                                                          \
    X(SceneNotSaved, "(default, not saved)", "(alapértelmezett, nincs mentve)")                                 \
    X(BackToScene, "Back to your scene", "Vissza a saját jelenethez")                                           \
    X(DemonstrationOf, "A demonstration scene:", "Bemutató jelenet:")                                           \
    /* --- overlays and false-colour views --- */                                                               \
    X(VertexNormals, "Vertex normals", "Csúcsnormálisok")                                                        \
    X(FaceNormals, "Face normals", "Lapnormálisok")                                                              \
    X(NormalLength, "Normal length", "Normálvektorok hossza")                                                    \
    X(Wireframe, "Wireframe (F1)", "Drótváz (F1)")                                                               \
    X(LightMarkers, "Lights in the scene", "Fényforrások a színtérben")                                          \
    X(ProbeArrows, "Probe vectors as arrows", "A szonda vektorai nyilakként")                                    \
    X(ArrowLength, "Arrow length", "Nyilak hossza")                                                              \
    X(FalseColour, "False-colour view", "Hamisszínes nézet")                                                    \
    X(FalseShaded, "Shaded (normal rendering)", "Árnyalt (szokásos kép)")                                        \
    X(FalseDi, "di, the diffuse factor", "di, a diffúz tényező")                                                 \
    X(FalseSi, "si, the specular factor", "si, a spekuláris tényező")                                            \
    X(FalseNormal, "Normal as colour (n * 0.5 + 0.5)", "Normálvektor színként (n * 0,5 + 0,5)")                  \
    X(FalseColourNote, "di and si: the largest over the enabled lights; white = 1",                              \
      "di és si: a bekapcsolt fényforrások közül a legnagyobb; fehér = 1")                                       \
    /* --- the probe's fields --- */                                                                            \
    X(ProbeHint, "Click a surface point to probe it (P)", "Kattints egy felületi pontra (P)")                    \
    X(ProbeNothing, "Background: no surface at this pixel", "Háttér: ebben a pixelben nincs felület")            \
    X(ProbeNearEdge, "Near a triangle edge: the GPU may show the neighbouring triangle",                         \
      "Háromszögél közelében: a GPU a szomszédos háromszöget is mutathatja")                                     \
    X(ProbePixel, "Pixel", "Pixel")                                                                              \
    X(ProbeTriangle, "Triangle", "Háromszög")                                                                    \
    X(ProbeDepth, "Depth", "Mélység")                                                                            \
    X(WorldPosition, "World position", "Világkoordináták")                                                       \
    X(TextureCoordinates, "Texture coordinates", "Textúrakoordináták")                                           \
    X(SurfaceNormal, "n, the surface normal", "n, a felületi normálvektor")                                      \
    X(FaceNormal, "Face normal", "Lapnormális")                                                                  \
    X(ToLight, "toLight, to the light", "toLight, a fényforrás felé")                                            \
    X(ToEye, "e, to the eye", "e, a szem felé")                                                                  \
    X(MirrorR, "r, the mirror direction", "r, a tükörirány")                                                     \
    X(HalfH, "h, the half vector", "h, a felezővektor")                                                          \
    X(Di, "di", "di")                                                                                            \
    X(Si, "si", "si")                                                                                            \
    X(Distance, "Distance", "Távolság")                                                                          \
    X(AttenuationFactor, "Attenuation factor", "Gyengülési tényező")                                             \
    X(AmbientTerm, "Ambient", "Ambiens")                                                                         \
    X(DiffuseTerm, "Diffuse", "Diffúz")                                                                          \
    X(SpecularTerm, "Specular", "Spekuláris")                                                                    \
    X(LitColour, "Lit (before the texture)", "Megvilágítva (textúra előtt)")                                     \
    X(TextureSample, "Texture sample", "Textúraminta")                                                           \
    X(FinalColour, "Final colour", "Végső szín")                                                                 \
    X(CpuReference, "CPU reference", "CPU-referencia")                                                           \
    X(GpuPixel, "GPU pixel", "GPU-pixel")                                                                        \
    X(Difference, "Difference (levels)", "Eltérés (szintek)")                                                    \
    X(Vertex, "Vertex", "Csúcs")                                                                                 \
    X(VertexValues, "Values at the vertices", "Értékek a csúcsokban")                                            \
    X(Weights, "Interpolation weights", "Interpolációs súlyok")                                                  \
    X(Value, "Value", "Érték")                                                                                   \
    X(EvaluatedFlat, "Flat: evaluated once, at the triangle's centre with the face normal",                      \
      "Konstans: egyszer, a háromszög közepén, a lapnormálissal számolva")                                       \
    X(EvaluatedGouraud, "Gouraud: evaluated at the vertices, the colour interpolated",                           \
      "Gouraud: a csúcsokban számolva, a szín interpolálva")                                                     \
    X(EvaluatedPhong, "Phong: evaluated here, with the interpolated, re-normalized normal",                      \
      "Phong: itt számolva, az interpolált, újranormált normálvektorral")                                        \
    /* --- buttons and settings --- */                                                                          \
    X(Save, "Save", "Mentés")                                                                                    \
    X(SaveAs, "Save as", "Mentés másként")                                                                       \
    X(Reload, "Reload", "Újratöltés")                                                                            \
    X(Open, "Open", "Megnyitás")                                                                                 \
    X(Apply, "Apply", "Alkalmaz")                                                                                \
    X(Cancel, "Cancel", "Mégse")                                                                                 \
    X(Close, "Close", "Bezárás")                                                                                 \
    X(Quit, "Quit (Esc)", "Kilépés (Esc)")                                                                       \
    X(Screenshot, "Screenshot (F12)", "Képernyőkép (F12)")                                                       \
    X(ReloadShaders, "Reload shaders (Ctrl+R)", "Árnyalók újrafordítása (Ctrl+R)")                               \
    X(Language, "Language", "Nyelv")                                                                             \
    X(Vsync, "Vertical sync", "Függőleges szinkron")                                                             \
    X(FrameTime, "Frame time", "Képkocka ideje")                                                                 \
    X(Multisampling, "Multisampling", "Többszörös mintavétel")                                                   \
    X(Triangles, "Triangles", "Háromszögek")                                                                     \
    /* --- messages --- */                                                                                      \
    X(MsgSaved, "Scene saved:", "Színtér mentve:")                                                               \
    X(MsgScreenshot, "Screenshot written:", "Képernyőkép mentve:")                                               \
    X(MsgShadersReloaded, "Shaders recompiled", "Árnyalók újrafordítva")                                         \
    X(MsgShaderError, "Shader error; the last good program is kept:",                                            \
      "Árnyalóhiba; az utolsó jó program marad:")                                                                \
    X(MsgSceneError, "Scene not loaded; the current scene is kept:",                                             \
      "A színtér nem töltődött be; a jelenlegi marad:")                                                          \
    X(MsgModelError, "Model not loaded:", "A modell nem töltődött be:")                                          \
    X(MsgTextureError, "Texture not readable, showing a checker:", "A textúra nem olvasható, sakktábla helyette:") \
    /* --- beyond the sheet --- */                                                                              \
    X(SpecularBlinnNormalized, "Blinn, normalized (energy-conserving)", "Blinn, normalizált (energiamegőrző)")   \
    X(SpotLight, "Spot light", "Reflektor (spotlámpa)")                                                          \
    X(ShadowsOn, "Shadows", "Árnyékok")                                                                          \
    X(NormalMapsOn, "Normal maps", "Normáltérképek")                                                             \
    X(SrgbOutput, "sRGB output (gamma)", "sRGB kimenet (gamma)")                                                 \
    X(ViewPitfallSplit, "Correct / mistakes side by side", "Helyes / hibás egymás mellett")                      \
    X(ViewCorrect, "Correct", "Helyes")                                                                          \
    X(ViewWithPitfalls, "With the mistakes:", "A hibákkal:")                                                     \
    X(OverrideModelMaterials, "Override the model's materials", "A modell anyagainak felülírása")                \
    X(MaterialEmission, "Emission", "Kibocsátás (emisszió)")                                                     \
    X(MaterialUnlit, "Unlit (emission only)", "Megvilágítatlan (csak emisszió)")                                 \
    X(MaterialOpacity, "Opacity", "Átlátszatlanság")                                                             \
    X(DiffuseMap, "Diffuse map", "Diffúz térkép")                                                                \
    X(SpecularMap, "Specular map", "Spekuláris térkép")                                                          \
    X(EmissionMap, "Emission map", "Emissziós térkép")                                                           \
    X(NormalMap, "Normal map", "Normáltérkép")                                                                   \
    X(SpinSpeed, "Spin (degrees/s)", "Forgás (fok/s)")                                                           \
    X(SpinAxis, "Spin axis", "Forgástengely")                                                                    \
    X(FollowsObject, "Follows an object (position and direction in its space):", "Egy objektumot követ (pozíció és irány annak terében):")\
    X(InnerCone, "Inner cone (degrees)", "Belső kúp (fok)")                                                      \
    X(OuterCone, "Outer cone (degrees)", "Külső kúp (fok)")                                                      \
    X(CastsShadows, "Casts shadows", "Árnyékot vet")                                                             \
    X(AttenuationPreset, "Preset", "Előbeállítás")                                                               \
    X(AttenuationChoose, "choose...", "válassz...")                                                              \
    X(LightRange, "Range (0 = unlimited)", "Hatótáv (0 = korlátlan)")                                          \
    X(ShadowMapView, "Shadow map", "Árnyéktérkép")                                                              \
    X(ShadowMapNone, "No light casts shadows in this view.", "Ebben a nézetben egy fény sem vet árnyékot.")   \
    /* --- the scene panel's help texts and small labels (ui/scene_panel.cpp; printf formats) --- */             \
    X(SpecularPhongShort, "Phong (r)", "Phong (r)")                                                              \
    X(SpecularBlinnShort, "Blinn (h)", "Blinn (h)")                                                              \
    X(HelpSrgbOutput,                                                                                            \
      "Off: the sheet's linear output. On: textures decoded from sRGB, lighting in linear space, "               \
      "the result encoded to sRGB (docs/beyond-the-sheet.md).",                                                  \
      "Ki: a feladatlap lineáris kimenete. Be: a textúrák sRGB-ből dekódolva, a megvilágítás "                   \
      "lineáris térben, az eredmény sRGB-be kódolva (docs/beyond-the-sheet.md).")                                \
    X(RendererTriangles, "%s, %zu triangles", "%s, %zu háromszög")                                               \
    X(PitfallsIntro,                                                                                             \
      "The classic mistakes, switched on. With \"%s\" they show on the right, the correct picture "              \
      "on the left.",                                                                                            \
      "A bekapcsolt klasszikus hibák. A „%s” nézetben jobb oldalt látszanak, a helyes kép bal "                  \
      "oldalt.")                                                                                                 \
    X(HelpNormalWithWorld,                                                                                       \
      "Visible with a non-uniform scale: the normals lean the wrong way.",                                       \
      "Nem egyenletes skálázásnál látszik: a normálvektorok rossz irányba dőlnek.")                              \
    X(HelpNormalW1, "The translation is added to the normal.", "Az eltolás hozzáadódik a normálvektorhoz.")      \
    X(HelpNoRenormalize,                                                                                         \
      "Phong shading: the highlight dims between vertices of a coarse mesh.",                                    \
      "Phong-árnyalás: durva hálón a csúcspontok között elhalványul a csillanás.")                               \
    X(HelpSpecularWithoutGate,                                                                                   \
      "A highlight appears on the side facing away from the light.",                                             \
      "A fénytől elforduló oldalon is megjelenik csillanás.")                                                    \
    X(DegreesPerSecond, "deg/s", "fok/s")                                                                        \
    X(FlySpeed, "Fly speed", "Repülési sebesség")                                                                \
    X(ModelFileShown, "Model: %s", "Modell: %s")                                                                 \
    X(HelpTexturePath,                                                                                           \
      "A path relative to the scene file's folder; Enter applies. A file that cannot be read "                   \
      "shows as a magenta checker.",                                                                             \
      "A színtérfájl mappájához viszonyított útvonal; az Enter alkalmazza. A nem olvasható fájl "                \
      "helyén bíbor sakktábla látszik.")                                                                         \
    X(HelpLightingMaps,                                                                                          \
      "Images that vary Kd, Ks and the emission over the surface, and a tangent-space normal map; "              \
      "per fragment, so in Phong shading (docs/beyond-the-sheet.md).",                                           \
      "Képek, amelyek a felületen változtatják a Kd-t, a Ks-t és az emissziót, és egy "                          \
      "érintőtérbeli normáltérkép; fragmensenként, így Phong-árnyalásban "                                       \
      "(docs/beyond-the-sheet.md).")                                                                             \
    X(HelpModelFile,                                                                                             \
      "A model file assimp reads (OBJ, glTF, PLY, ...), relative to the current folder or "                      \
      "absolute.",                                                                                               \
      "Az assimp által olvasható modellfájl (OBJ, glTF, PLY, ...), a jelenlegi mappához "                        \
      "viszonyított vagy abszolút útvonallal.")                                                                  \
    X(HelpModelFileWeb,                                                                                          \
      "An OBJ or glTF (.gltf, .glb) model file, relative to the current folder or absolute.",                    \
      "OBJ vagy glTF (.gltf, .glb) modellfájl, a jelenlegi mappához viszonyított vagy abszolút "                 \
      "útvonallal.")                                                                                             \
    X(HelpCastsShadows,                                                                                          \
      "Shadow mapping, one light per view (docs/beyond-the-sheet.md); View > Shadows switches all "              \
      "off.",                                                                                                    \
      "Árnyéktérképezés, nézetenként egy fényforrással (docs/beyond-the-sheet.md); a Nézet > "                   \
      "Árnyékok mindet kikapcsolja.")                                                                            \
    X(HelpAttenuation,                                                                                           \
      "1 / (c + l d + q d^2), d the distance to the light",                                                      \
      "1 / (c + l d + q d^2), d a fényforrás távolsága")                                                         \
    X(AttenuationNone, "none (1, 0, 0)", "nincs (1, 0, 0)")                                                      \
    X(AttenuationDistance, "distance %d", "távolság %d")                                                         \
    X(AttenuationPlot, "attenuation, d = 0 to %.1f", "gyengülés, d = 0 – %.1f")                                  \
    X(LightAnimateCentre, "Centre", "Középpont")                                                                 \
    X(MsgShaderErrorKept,                                                                                        \
      "Shader error: keeping the last good shaders",                                                             \
      "Árnyalóhiba: a legutóbbi jó árnyalók maradnak")                                                           \
    /* --- background model loading (the window's progress bar; %d: counts) --- */                              \
    X(LoadingModel, "Loading", "Betöltés:")                                                                      \
    X(LoadingFiles, "file %d of %d done", "%d. fájl kész (összesen %d)")                                        \
    X(LoadingQueued, "%d more waiting", "még %d vár")                                                          \
    /* --- the exercise window's shader editor (app/shader_editor) --- */                                        \
    X(ShaderEditor, "Your shaders", "A shadereid")                                                               \
    X(SaveAndCheck, "Save and check (Ctrl+S)", "Mentés és ellenőrzés (Ctrl+S)")                                \
    X(EditorModified, "modified, not saved", "módosítva, nincs mentve")                                         \
    /* --- the exercise window (app/exercise_*; its log on stderr stays English, for scripts) --- */            \
    X(ExerciseWindowTitle, "LightLab exercise: %s", "LightLab feladat: %s")                                      \
    X(ExercisePanel, "Exercise", "Feladat")                                                                      \
    X(ExerciseChecking, "checking...", "ellenőrzés…")                                                            \
    X(ExerciseCheckNotStarted, "the check could not be started", "az ellenőrzés nem indult el")                  \
    X(ExerciseCheckError, "the check stopped: %s", "az ellenőrzés leállt: %s")                                   \
    X(ExerciseNotBuilt,                                                                                          \
      "the shaders did not build: the last good program stays",                                                  \
      "a shaderek nem fordultak le: a legutóbbi jó program marad")                                               \
    X(ExerciseLastGoodStays, "%s: the last good program stays", "%s: a legutóbbi jó program marad")              \
    X(ExerciseReloaded, "shaders reloaded", "a shaderek újratöltve")                                             \
    X(ExerciseWarnings, "Warnings", "Figyelmeztetések")                                                          \
    X(ExercisePixel, "pixel", "pixel")                                                                           \
    X(ExerciseStudent, "student", "hallgató")                                                                    \
    X(ExerciseReference, "reference", "referencia")                                                              \
    X(ExerciseDifference, "difference", "eltérés")                                                               \
    X(ExerciseDiffuse, "diffuse", "diffúz")                                                                      \
    X(ExerciseSpecular, "specular", "spekuláris")                                                                \
    X(ExerciseSum, "sum", "összeg")                                                                              \
    X(ExerciseScene, "scene", "jelenet")                                                                         \
    X(ExerciseLightPosition, "light position", "fényforrás helye")                                               \
    X(ExerciseLightDirection, "light direction", "fényforrás iránya")                                            \
    X(ExerciseReset, "reset camera and light", "kamera és fényforrás visszaállítása")                            \
    X(ExerciseDragHint,                                                                                          \
      "drag the views to turn the camera, wheel to zoom, right-drag to pan",                                     \
      "a nézetek húzása forgatja a kamerát, a görgő nagyít, a jobb gombos húzás eltolja a képet")

enum class StringId {
#define LIGHTLAB_STRING_ID(id, en, hu) id,
    LIGHTLAB_STRINGS(LIGHTLAB_STRING_ID)
#undef LIGHTLAB_STRING_ID
    Count
};
constexpr std::size_t kStringCount = std::size_t(StringId::Count);

// Language: scene/language.hpp.

// The language tr() uses; English until set.
Language current_language();
void set_language(Language language);
const char* language_name(Language language);  // in that language: "English", "Magyar"

// A string's text (UTF-8) in the current language, or in `language`.
const char* tr(StringId id);
const char* tr(StringId id, Language language);
const char* string_id_name(StringId id);  // "ShadingFlat": for tests and messages
// The id of that name (scene/shape_params.hpp names its labels so); none if no id has it.
std::optional<StringId> string_id_named(std::string_view name);

// The Unicode ranges every text above lies in, as pairs [first, last] ending
// with 0: what the UI font must have (ImGui's glyph-range format; ImWchar is
// 16 bits). Basic Latin, Latin-1 (á é í ó ö ú ü), Latin Extended-A (ő ű),
// General Punctuation (– …).
const std::uint16_t* ui_glyph_ranges();

// The enums' labels, in the current language.
const char* tr(ShadingMode mode);
const char* tr(TermSet terms);
const char* tr(SpecularModel model);
const char* tr(LightType type);
const char* tr(ShapeKind shape);
const char* tr(DebugView view);

}  // namespace lightlab
