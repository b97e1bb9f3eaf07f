# User-interface translations (DESIGN §2): Qt Linguist .ts files, compiled to
# .qm at build time and embedded as the Qt resource ":/i18n/weldbench_<lang>.qm"
# in the static library weldbench_translations (app/gui/language.cpp loads it).
#
# `ninja update_translations` reruns lupdate over app/gui, widgets,
# algorithms, calibration and production (the QT_TRANSLATE_NOOP("wb::Params", ...) labels
# of the stage declarations), adding new strings as unfinished; translate them
# in Qt Linguist (`linguist translations/weldbench_de.ts`) or by editing the
# XML. Unfinished strings show in English.
find_package(Qt5 5.15 REQUIRED COMPONENTS Core LinguistTools)

set(WB_TS_FILES
  ${CMAKE_CURRENT_SOURCE_DIR}/weldbench_de.ts
  ${CMAKE_CURRENT_SOURCE_DIR}/weldbench_zh_CN.ts)
set_source_files_properties(${WB_TS_FILES} PROPERTIES OUTPUT_LOCATION ${CMAKE_CURRENT_BINARY_DIR}/i18n)
qt5_add_translation(WB_QM_FILES ${WB_TS_FILES})

set(_qrc ${CMAKE_CURRENT_BINARY_DIR}/weldbench_translations.qrc)
set(_qrc_text "<RCC>\n  <qresource prefix=\"/i18n\">\n")
foreach(_qm IN LISTS WB_QM_FILES)
  get_filename_component(_name ${_qm} NAME)
  string(APPEND _qrc_text "    <file alias=\"${_name}\">i18n/${_name}</file>\n")
endforeach()
string(APPEND _qrc_text "  </qresource>\n</RCC>\n")
file(WRITE ${_qrc}.in "${_qrc_text}")
configure_file(${_qrc}.in ${_qrc} COPYONLY)  # rewritten only when it changes
qt5_add_resources(WB_QRC_SOURCES ${_qrc})

add_library(weldbench_translations STATIC ${WB_QRC_SOURCES} ${WB_QM_FILES})
target_link_libraries(weldbench_translations PUBLIC Qt5::Core)

add_custom_target(update_translations
  COMMAND Qt5::lupdate -recursive -locations none -extensions cpp,h -I ${PROJECT_SOURCE_DIR}
          ${PROJECT_SOURCE_DIR}/app/gui ${PROJECT_SOURCE_DIR}/widgets ${PROJECT_SOURCE_DIR}/algorithms
          ${PROJECT_SOURCE_DIR}/calibration ${PROJECT_SOURCE_DIR}/production
          -ts ${WB_TS_FILES}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  COMMENT "lupdate: app/gui, widgets, algorithms, calibration, production -> translations/*.ts"
  VERBATIM)
