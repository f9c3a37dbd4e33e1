# The documentation: every relative link of README.md and docs/ resolves (the tutorial's
# commands are run by tests/tutorial).
add_test(NAME docs.relative_links
         COMMAND ${CSM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_links.py ${PROJECT_SOURCE_DIR}
                 README.md docs macro/README.md tools/README.md)
# The checker itself finds the two broken links of its fixture, and only those.
add_test(NAME docs.check_links_finds_broken_links
         COMMAND ${CSM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_links.py
                 ${CMAKE_CURRENT_SOURCE_DIR}/data broken-links.md)
set_tests_properties(docs.check_links_finds_broken_links PROPERTIES
                     PASS_REGULAR_EXPRESSION
                     "^broken-links.md:3: no-such-page.md\nbroken-links.md:4: figures/none.png\n$")
set_tests_properties(docs.relative_links docs.check_links_finds_broken_links PROPERTIES
                     LABELS docs TIMEOUT 30)

csm_scale_time_limits()
